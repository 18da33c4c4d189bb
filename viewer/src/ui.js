// The page around the 3D view: the result's summary and the shown keyframe's record (a panel
// that folds away, its state remembered), the transition the playhead is in, the display
// toggles, missing meshes, the infeasible banner and the timeline.

import { el, fmt } from './dom.js';
import { keyframeRecord, transitionRecord } from './records.js';
import { buildTimeline } from './timeline-bar.js';

const FOLDED_KEY = 'nspg-viewer.info-folded';

function remembered() {
  try { return window.localStorage.getItem(FOLDED_KEY) === '1'; } catch { return false; }
}

function remember(folded) {
  try { window.localStorage.setItem(FOLDED_KEY, folded ? '1' : '0'); } catch { /* file:// may refuse */ }
}

function summaryLine(scene) {
  const r = scene.result;
  const parts = [`${r.robot.name} · ${r.method} · ${scene.postures.length} posture(s) · `,
    el('span', { class: r.success ? 'nspg-ok' : 'nspg-fail' },
      r.success ? 'all found' : `success ${fmt(r.stats.success_rate, 1)}%`)];
  const t = scene.trajectory;
  if (t) {
    const bad = t.infeasible.length;
    parts.push(` · trajectory ${fmt(t.duration, 1)} s` + (t.repetitions > 1 ? ` (repetition ${t.repetition + 1} of ${t.repetitions})` : '') +
      `, ${t.pieces.length} piece(s), `,
      el('span', { class: bad ? 'nspg-fail' : 'nspg-ok' }, bad ? `${bad} infeasible transition(s)` : 'every transition feasible'));
  }
  return el('div', { class: 'sub' }, ...parts);
}

// The figures of `python -m nspg.plot` found beside the page when it was written.
function plotLinks(plots) {
  if (!plots.length) return '';
  const links = [];
  for (const href of plots) {
    if (links.length) links.push(' · ');
    links.push(el('a', { href, target: '_blank' }, href.replace(/^plots\//, '').replace(/\.png$/, '')));
  }
  return el('div', { class: 'sub', id: 'nspg-plots' }, 'plots: ', ...links);
}

export function buildPage(root, scene, timeline, handlers) {
  const r = scene.result;
  const fold = el('button', { id: 'nspg-info-toggle', title: 'fold / unfold this panel (i)' });
  const info = el('div', { id: 'nspg-info', class: 'nspg-panel' });
  const record = el('div', { id: 'nspg-record' });
  const transition = el('div', { id: 'nspg-transition' });
  const details = el('div', { class: 'details' },
    summaryLine(scene),
    r.scenario.description ? el('details', { class: 'sub', id: 'nspg-description' },
      el('summary', {}, 'scenario description'), r.scenario.description) : '',
    plotLinks(scene.plots || []),
    record, transition);
  info.append(el('div', { class: 'head' }, el('h1', {}, r.scenario.name), fold), details);
  const setFolded = (on) => {
    info.classList.toggle('folded', on);
    fold.textContent = on ? '▸ details' : '▾ fold';
    remember(on);
  };
  fold.addEventListener('click', () => setFolded(!info.classList.contains('folded')));
  setFolded(remembered());

  const toggles = {};
  const controls = el('div', { id: 'nspg-controls', class: 'nspg-panel' }, el('b', {}, 'Show'));
  for (const [key, label, on] of [
    ['visual', 'robot (visual meshes)', true],
    ['collision', 'collision geometry (hulls)', false],
    ['environment', 'environment', true],
    ['contacts', 'contacts and friction cones', true],
    ['wrenches', 'contact wrenches', true],
    ['com', 'CoM and its projection', true],
  ]) {
    const box = el('input', { type: 'checkbox', id: `nspg-toggle-${key}` });
    box.checked = on;
    box.addEventListener('change', () => handlers.onToggle(key, box.checked));
    toggles[key] = box;
    controls.append(el('label', {}, box, ' ' + label));
  }
  const follow = el('input', { type: 'checkbox', id: 'nspg-follow' });
  follow.addEventListener('change', () => handlers.onFollow(follow.checked));
  controls.append(el('label', { title: 'the camera moves with the robot' }, follow, ' camera follows the robot'));
  controls.append(el('button', { id: 'nspg-frame', title: 'frame the robot (f)', onclick: () => handlers.onFrame() }, 'frame the robot'));
  controls.append(el('div', { id: 'nspg-legend' },
    'Red arrows: contact forces (1 m per m·g); purple: moments. Green: friction cones (atan μ). ',
    'Yellow: CoM. Orange: collision shapes; red: in collision. ',
    scene.trajectory ? 'Timeline: red bands infeasible transitions, dark marks splits; blue waypoints lettered by kind (L lift-off, S swing, T touch-down, M midpoint, Y steer, R roll). ' : '',
    'Keys: space play/pause, ←/→ keyframe, f frame the robot, i fold the panel; drag to orbit, wheel to zoom.'));

  const parts = [info, controls];
  const notes = scene.warnings || [];
  if (scene.missing_meshes.length || notes.length) {
    const list = el('ul', { style: 'margin:0;padding-left:18px' });
    for (const w of notes) list.append(el('li', {}, w));
    for (const m of scene.missing_meshes)
      list.append(el('li', {}, `mesh not found: ${m.uri} (link ${m.link}; tried ${m.tried.join(', ') || 'nothing'})`));
    const head = scene.missing_meshes.length
      ? `${scene.missing_meshes.length} visual mesh(es) not found: drawn as magenta wire boxes` : 'Warnings';
    parts.push(el('div', { id: 'nspg-warnings', class: 'nspg-panel' }, el('h2', {}, head), list));
  }
  const banner = el('div', { id: 'nspg-banner' });
  banner.hidden = true;
  const bar = buildTimeline(scene, timeline, handlers);
  parts.push(banner, bar.panel);
  root.append(...parts);

  let shownTransition;
  return {
    toggles,
    speed: bar.speed,
    setPlaying: (on) => bar.setPlaying(on),
    show: (pos, keyframe, text) => bar.show(pos, keyframe, text),
    toggleFolded: () => fold.click(),
    folded: () => info.classList.contains('folded'),
    showRecord(k) { record.replaceChildren(...keyframeRecord(scene, k)); },
    /**
     * The record of the transition the playhead is in (null: none), and the banner over the
     * infeasible interval `bad` ([t0, t1], of transition `badT`; null: none).
     */
    showTransition(t, bad, badT) {
      if (t !== shownTransition) {
        shownTransition = t;
        transition.replaceChildren(...(t ? transitionRecord(t) : []));
      }
      banner.hidden = !bad;
      if (bad)
        banner.textContent = `INFEASIBLE transition ${badT ? badT.label : ''} (${bad[0].toFixed(2)} – ${bad[1].toFixed(2)} s)` +
          (badT && badT.reason ? `: ${badT.reason}` : '');
    },
    bannerShown: () => !banner.hidden,
  };
}

export function showError(root, text) {
  root.replaceChildren(el('div', { id: 'nspg-error' }, text));
}
