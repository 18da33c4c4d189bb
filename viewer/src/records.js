// The records the page shows: the keyframe's (the start, a posture with its search, statics,
// clearance and failure, or a waypoint a transition's repair inserted) and the transition the
// playhead is in.

import { el, fmt, metres, table } from './dom.js';

function contactsOf(stance) { return stance.map((c) => c.frame).join(', ') || '—'; }

function clearanceRows(c) {
  if (!c) return [];
  return [
    ['clearance', `${metres(c.environment)}` + (c.obstacle ? ` (${c.link} – ${c.obstacle})` : '')],
    ['self clearance', `${metres(c.self)}` + (c.self_pair ? ` (${c.self_pair.replace('/', ' – ')})` : '')],
  ];
}

function postureRecord(scene, p) {
  const reps = scene.postures.some((q) => q.repetition > 0);
  const rows = [
    ['posture', p.label + (reps ? '' : ` of ${scene.postures.length}`)],
    ['result', el('span', { class: p.success ? 'nspg-ok' : 'nspg-fail' }, p.success ? 'found' : 'FAILED')],
    ['time', `${fmt(p.time_s * 1000, 2)} ms`],
    ['iterations', p.iterations],
    ['IK residual', `${fmt(p.ik_residual.position)} m, ${fmt(p.ik_residual.orientation)} rad`],
    ['statics residual', p.statics_residual.force === null ? 'not solved'
      : `force ${fmt(p.statics_residual.force)}, moment ${fmt(p.statics_residual.moment)} m (over m·g)`],
    ['displacement', el('span', {
      title: '‖q_i ⊖ q_seed‖: the norm of the tangent vector from the posture that seeded it ' +
        '(the previous found one, or the start) to this one; its coordinates are the base\'s ' +
        'translation (m), the base\'s rotation and the joints (rad)',
    }, `${fmt(p.displacement)} (config. norm: m and rad)`)],
    ...clearanceRows(p.clearance),
    ['contacts', contactsOf(p.stance)],
    ['stability on', contactsOf(p.stability_stance)],
    ['rejected', `${p.failures.failed_candidates} (collision ${p.failures.collision}, stability ${p.failures.stability}, IK ${p.failures.ik})`],
  ];
  const parts = [table(rows)];
  if (!p.success) parts.push(el('div', { class: 'nspg-message', id: 'nspg-message' }, 'Why: ' + (p.message || '(no message)')));
  if (p.collisions.length)
    parts.push(el('div', { class: 'nspg-collisions', id: 'nspg-collisions' },
      el('b', {}, `In collision (${p.collisions.length}):`),
      ...p.collisions.map((c) => el('div', {}, `${c.first} – ${c.second}${c.self ? ' (self)' : ''}`))));
  return parts;
}

/** Keyframe k's record, as elements. */
export function keyframeRecord(scene, k) {
  const key = scene.keyframes[k];
  if (key.posture < 0)
    return [el('div', {}, el('b', {}, 'start'), ': q_start, the posture the sequence starts from')];
  if (key.waypoint !== undefined && key.waypoint >= 0) {
    const t = scene.trajectory.transitions.find((x) => x.to === key.posture);
    const w = t.waypoints[key.waypoint];
    return [table([
      ['waypoint', key.label],
      ['kind', w.kind],
      ['inserted by', `the repair of ${t.label}`],
      ['contacts', contactsOf(w.stance)],
    ])];
  }
  return postureRecord(scene, scene.postures[key.posture]);
}

/** A transition's record, as elements. */
export function transitionRecord(t) {
  const kinds = t.waypoints.map((w) => w.kind);
  return [
    el('div', { class: 'nspg-title' }, `transition ${t.label}`),
    table([
      ['result', el('span', { class: t.feasible ? 'nspg-ok' : 'nspg-fail' }, t.feasible ? 'feasible' : 'INFEASIBLE')],
      ['duration', `${fmt(t.duration, 2)} s (${fmt(t.t0, 2)} – ${fmt(t.t1, 2)} s)`],
      ['samples', `${t.samples} checked`],
      ['worst drift', `${fmt(t.worst_drift === null ? null : 1000 * t.worst_drift, 2)} mm (held contacts)`],
      ['min clearance', metres(t.min_clearance)],
      ['repairs', kinds.length ? `${kinds.length} waypoint(s): ${kinds.join(', ')}` : 'none'],
    ]),
    t.feasible ? '' : el('div', { class: 'nspg-message' }, 'Why: ' + (t.reason || '(no reason given)')),
  ];
}
