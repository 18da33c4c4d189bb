// The page around the 3D view: the result's summary and the shown posture's record, the
// display toggles, missing meshes, and the timeline (slider, play, posture ticks).

function el(tag, attrs = {}, ...children) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (k === 'class') e.className = v;
    else if (k.startsWith('on')) e.addEventListener(k.slice(2), v);
    else e.setAttribute(k, v);
  }
  for (const c of children) e.append(c instanceof Node ? c : document.createTextNode(String(c)));
  return e;
}

const fmt = (x, digits = 3) => (x === null || x === undefined ? '—' :
  typeof x === 'number' ? (Math.abs(x) !== 0 && (Math.abs(x) < 1e-3 || Math.abs(x) >= 1e5)
    ? x.toExponential(2) : x.toFixed(digits)) : String(x));

export function buildPage(root, scene, handlers) {
  const r = scene.result;
  const info = el('div', { id: 'nspg-info', class: 'nspg-panel' });
  const summary = el('div', {},
    el('h1', {}, r.scenario.name),
    el('div', { class: 'sub' },
      `${r.robot.name} · ${r.method} · ${scene.postures.length} posture(s) · `,
      el('span', { class: r.success ? 'nspg-ok' : 'nspg-fail' },
        r.success ? 'all found' : `success ${fmt(r.stats.success_rate, 1)}%`)),
    r.scenario.description ? el('div', { class: 'sub' }, r.scenario.description) : '');
  const record = el('div', { id: 'nspg-record' });
  info.append(summary, record);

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
  controls.append(el('div', { id: 'nspg-legend' },
    'Red arrows: contact forces (1 m per m·g); purple: moments. Green: friction cones (atan μ). ',
    'Yellow: CoM. Orange: collision shapes; red: in collision. ',
    'Keys: space play/pause, ←/→ posture, drag to orbit, wheel to zoom.'));

  const parts = [info, controls];
  if (scene.missing_meshes.length) {
    const list = el('ul', { style: 'margin:0;padding-left:18px' });
    for (const m of scene.missing_meshes)
      list.append(el('li', {}, `mesh not found: ${m.uri} (link ${m.link}; tried ${m.tried.join(', ') || 'nothing'})`));
    parts.push(el('div', { id: 'nspg-warnings', class: 'nspg-panel' },
      el('h2', {}, `${scene.missing_meshes.length} visual mesh(es) not found: drawn as magenta wire boxes`), list));
  }

  const slider = el('input', { type: 'range', id: 'nspg-slider', min: 0, max: Math.max(scene.steps.count - 1, 0), step: 1, value: 0 });
  slider.addEventListener('input', () => handlers.onStep(Number(slider.value)));
  const play = el('button', { id: 'nspg-play', title: 'play / pause (space)', onclick: () => handlers.onPlay() }, '▶ play');
  const prev = el('button', { id: 'nspg-prev', title: 'previous posture (←)', onclick: () => handlers.onKeyframe(-1) }, '◀ prev');
  const next = el('button', { id: 'nspg-next', title: 'next posture (→)', onclick: () => handlers.onKeyframe(1) }, 'next ▶');
  const speed = el('select', { id: 'nspg-speed', title: 'postures per second' });
  for (const s of [0.5, 1, 2, 4, 8]) speed.append(el('option', { value: s }, `${s} /s`));
  speed.value = '2';
  speed.addEventListener('change', () => handlers.onSpeed(Number(speed.value)));
  const label = el('span', { id: 'nspg-step-label' });
  const ticks = el('div', { id: 'nspg-ticks' });
  scene.keyframes.forEach((k, i) => {
    const p = k.posture >= 0 ? scene.postures[k.posture] : null;
    const d = el('div', { class: p ? (p.success ? '' : 'fail') : 'start', title: p ? `${k.label}: ${p.success ? 'found' : 'FAILED: ' + p.message}` : k.label });
    d.addEventListener('click', () => handlers.onStep(k.step));
    ticks.append(d);
  });
  parts.push(el('div', { id: 'nspg-timeline', class: 'nspg-panel' },
    el('div', { class: 'row' }, prev, play, next, slider, speed, label), ticks));
  root.append(...parts);

  return {
    toggles,
    setPlaying(on) { play.textContent = on ? '|| pause' : '▶ play'; },
    setStep(step, keyframe, t) {
      slider.value = String(step);
      const k = scene.keyframes[keyframe];
      label.textContent = `step ${step + 1}/${scene.steps.count} · ${k.label}` + (t > 0 ? ` → next (t = ${t.toFixed(2)})` : '');
      [...ticks.children].forEach((d, i) => d.classList.toggle('current', i === keyframe));
    },
    showRecord(keyframe) {
      const k = scene.keyframes[keyframe];
      record.replaceChildren();
      if (k.posture < 0) {
        record.append(el('div', {}, el('b', {}, 'start'), ': q_start, the posture the sequence starts from'));
        return;
      }
      const p = scene.postures[k.posture];
      const rows = [
        ['posture', `${p.index}` + (r.stats && scene.postures.some((q) => q.repetition > 0) ? ` (repetition ${p.repetition})` : '')],
        ['result', el('span', { class: p.success ? 'nspg-ok' : 'nspg-fail' }, p.success ? 'found' : 'FAILED')],
        ['time', `${fmt(p.time_s * 1000, 2)} ms`],
        ['iterations', p.iterations],
        ['IK residual', `${fmt(p.ik_residual.position)} m, ${fmt(p.ik_residual.orientation)} rad`],
        ['statics residual', p.statics_residual.force === null ? 'not solved'
          : `force ${fmt(p.statics_residual.force)}, moment ${fmt(p.statics_residual.moment)} m (over m·g)`],
        ['displacement', fmt(p.displacement)],
        ['contacts', p.stance.map((c) => c.frame).join(', ')],
        ['stability on', p.stability_stance.map((c) => c.frame).join(', ')],
        ['rejected', `${p.failures.failed_candidates} (collision ${p.failures.collision}, stability ${p.failures.stability}, IK ${p.failures.ik})`],
      ];
      const table = el('table', {});
      for (const [a, b] of rows) table.append(el('tr', {}, el('td', {}, a), el('td', {}, b)));
      record.append(table);
      if (!p.success) record.append(el('div', { class: 'nspg-message', id: 'nspg-message' }, 'Why: ' + (p.message || '(no message)')));
      if (p.collisions.length)
        record.append(el('div', { class: 'nspg-collisions', id: 'nspg-collisions' },
          el('b', {}, `In collision (${p.collisions.length}):`),
          ...p.collisions.map((c) => el('div', {}, `${c.first} – ${c.second}${c.self ? ' (self)' : ''}`))));
    },
  };
}

export function showError(root, text) {
  root.replaceChildren(el('div', { id: 'nspg-error' }, text));
}
