// The timeline panel: prev / play / next, the slider, the speed, the label, and the track
// under the slider: for postures a cell per keyframe; for a trajectory the keyframes as ticks
// at their times (the start, postures, waypoints by kind), the infeasible transitions as red
// bands, the splits as dark marks, and the playhead.

import { el } from './dom.js';

const KIND_LETTER = { 'lift-off': 'L', swing: 'S', 'touch-down': 'T', midpoint: 'M', steer: 'Y', roll: 'R' };

/** A waypoint kind's letter on the track (an unknown kind: its first letter). */
export const kindLetter = (kind) => KIND_LETTER[kind] || String(kind || '·')[0].toUpperCase();

function postureTrack(scene, handlers) {
  const track = el('div', { id: 'nspg-ticks' });
  scene.keyframes.forEach((k, i) => {
    const p = k.posture >= 0 ? scene.postures[k.posture] : null;
    const d = el('div', {
      class: p ? (p.success ? '' : 'fail') : 'start',
      title: p ? `${k.label}: ${p.success ? 'found' : 'FAILED: ' + p.message}` : k.label,
    });
    d.addEventListener('click', () => handlers.onKeyframe(i));
    track.append(d);
  });
  return { track, cells: [...track.children], playhead: null };
}

function splitTitle(scene, s) {
  const skipped = s.skipped.map((i) => {
    const p = scene.postures[i];
    return p ? `${p.label} ${p.success ? 'found' : 'not found: ' + p.message}` : `posture index ${i}`;
  });
  return `split at ${s.time.toFixed(2)} s: the trajectory stops here and starts again` +
    (skipped.length ? ` (${skipped.join('; ')})` : '');
}

function trajectoryTrack(scene, handlers) {
  const T = Math.max(scene.trajectory.duration, 1e-9);
  const at = (t) => `${(100 * t) / T}%`;
  const track = el('div', { id: 'nspg-track' });
  for (const [a, b] of scene.trajectory.infeasible)
    track.append(el('div', {
      class: 'infeasible', style: `left:${at(a)};width:${(100 * (b - a)) / T}%`,
      title: `infeasible transition, ${a.toFixed(2)} – ${b.toFixed(2)} s`,
    }));
  for (const s of scene.trajectory.splits)
    track.append(el('div', { class: 'split', style: `left:${at(s.time)}`, title: splitTitle(scene, s) }));
  const cells = scene.keyframes.map((k, i) => {
    const waypoint = k.waypoint >= 0;
    const p = k.posture >= 0 ? scene.postures[k.posture] : null;
    const d = el('div', {
      class: 'tick ' + (waypoint ? 'waypoint' : p ? 'posture' : 'start'),
      style: `left:${at(k.time)}`, title: `${k.label} (${k.time.toFixed(2)} s)`,
    }, waypoint ? kindLetter(k.kind) : '');
    d.addEventListener('click', () => handlers.onKeyframe(i));
    track.append(d);
    return d;
  });
  const playhead = el('div', { class: 'playhead' });
  track.append(playhead);
  return { track, cells, playhead, at };
}

export function buildTimeline(scene, timeline, handlers) {
  const traj = timeline.kind === 'trajectory';
  const slider = el('input', {
    type: 'range', id: 'nspg-slider', min: 0, max: timeline.end, step: traj ? 'any' : 1, value: 0,
  });
  slider.addEventListener('input', () => handlers.onSeek(Number(slider.value)));
  const play = el('button', { id: 'nspg-play', title: 'play / pause (space)', onclick: () => handlers.onPlay() }, '▶ play');
  const prev = el('button', { id: 'nspg-prev', title: 'previous keyframe (←)', onclick: () => handlers.onStepKeyframe(-1) }, '◀ prev');
  const next = el('button', { id: 'nspg-next', title: 'next keyframe (→)', onclick: () => handlers.onStepKeyframe(1) }, 'next ▶');
  const speed = el('select', { id: 'nspg-speed', title: traj ? 'playback speed (1×: real time)' : 'postures per second' });
  const speeds = traj ? [0.25, 0.5, 1, 2, 4] : [0.5, 1, 2, 4, 8];
  for (const s of speeds) speed.append(el('option', { value: s }, traj ? `${s}×` : `${s} /s`));
  speed.value = traj ? '1' : '2';
  speed.addEventListener('change', () => handlers.onSpeed(Number(speed.value)));
  const label = el('span', { id: 'nspg-step-label' });
  const bar = traj ? trajectoryTrack(scene, handlers) : postureTrack(scene, handlers);
  const panel = el('div', { id: 'nspg-timeline', class: 'nspg-panel' },
    el('div', { class: 'row' }, prev, play, next, speed, label),
    el('div', { class: 'row' }, slider), bar.track);
  return {
    panel,
    speed: Number(speed.value),
    setPlaying(on) { play.textContent = on ? '|| pause' : '▶ play'; },
    show(pos, keyframe, text) {
      slider.value = String(pos);
      label.textContent = text;
      bar.cells.forEach((d, i) => d.classList.toggle('current', i === keyframe));
      if (bar.playhead) bar.playhead.style.left = bar.at(pos);
    },
  };
}
