// The trajectory timeline of an open viewer page (viewer.test.mjs): real-time playing at 1×
// and 2× on the page's clock, which the test moves, the keyframe ticks (the start, postures, waypoints by kind) and jumping to them, the
// infeasible intervals red on the track with a banner while the playhead is in one (also when
// played into), the splits, and the transition's record.

const stats = (page) => page.evaluate(() => window.nspgViewer.stats());

/**
 * Plays at `speed` from `from` on the page's clock (Playwright's, installed before the page
 * loaded; viewer.test.mjs): the clock is paused, play() pressed, then moved on `chunks` times by
 * `ms` each. Each move fires the page's pending animation frame once, at the new time, so the
 * position after k moves is exactly from + speed·k·ms/1000 however slowly the machine renders.
 * The robot's meshes are hidden (the clock is tested, not the renderer). Returns the positions
 * after each move and the frames drawn.
 */
async function played(page, from, speed, ms, chunks) {
  await pauseClock(page);
  const frames0 = (await stats(page)).framesRendered;
  await page.evaluate(([p, v]) => {
    window.nspgViewer.setVisible('visual', false);
    window.nspgViewer.setPosition(p);
    window.nspgViewer.setSpeed(v);
    window.nspgViewer.play();
  }, [from, speed]);
  const positions = [];
  for (let k = 0; k < chunks; k++) {
    await page.clock.fastForward(ms);
    positions.push((await stats(page)).position);
  }
  const s = await stats(page);
  await page.evaluate(() => { window.nspgViewer.pause(); window.nspgViewer.setVisible('visual', true); });
  return { positions, frames: s.framesRendered - frames0, playing: s.playing };
}

/** Pauses the page's clock (a little ahead of its time now); it moves only when the test moves it. */
export async function pauseClock(page) {
  await page.clock.pauseAt((await page.evaluate(() => Date.now())) + 100);
}

/** Runs the checks with `check(cond, message)`; returns how many. */
export async function checkTrajectory(page, check) {
  let n = 0;
  const c = (cond, msg) => { check(cond, msg); n++; };
  const traj = await page.evaluate(() => window.NSPG_SCENE.trajectory);
  const keys = await page.evaluate(() => window.NSPG_SCENE.keyframes);
  const s = await stats(page);
  c(s.end > 2.5 && Math.abs(s.end - traj.duration) < 1e-9, `a trajectory of ${s.end} s to play`);
  c(s.steps <= 1500, `at most 1500 exported steps (${s.steps})`);

  // Real time: the position follows the page's clock at the speed chosen, exactly (the clock is
  // the test's: the machine's load can't change what is checked).
  for (const [speed, ms, chunks] of [[1, 500, 5], [2, 250, 4]]) {
    const r = await played(page, 0, speed, ms, chunks);
    console.log(`played at ${speed}×`, JSON.stringify(r));
    const want = r.positions.map((_, k) => speed * (k + 1) * ms / 1000);
    c(r.positions.every((p, k) => Math.abs(p - want[k]) < 1e-9),
      `${speed}×: ${speed} s of trajectory per s of the clock (${r.positions.map((p) => p.toFixed(3))} at ${ms} ms steps)`);
    c(r.playing && r.frames >= chunks, `still playing, a frame drawn per step of the clock (${r.frames})`);
  }
  c(/ s · /.test((await stats(page)).label), 'the label gives the time in s');
  await page.evaluate(() => window.nspgViewer.setSpeed(1));
  await page.selectOption('#nspg-speed', '0.5');
  c((await stats(page)).speed === 0.5, 'the speed menu sets the speed');
  await page.selectOption('#nspg-speed', '1');

  // Between two exported steps the page interpolates: halfway, the CoM is the steps' mean.
  const mid = await page.evaluate(() => {
    const raw = window.NSPG_SCENE.steps;
    const decode = (b64, T) => { const s = atob(b64); const u = new Uint8Array(s.length); for (let i = 0; i < s.length; i++) u[i] = s.charCodeAt(i); return new T(u.buffer); };
    const time = decode(raw.time, Float64Array), piece = decode(raw.piece, Int32Array), com = decode(raw.com, Float32Array);
    let i = Math.floor(raw.count / 2);
    while (i + 1 < raw.count && (piece[i + 1] !== piece[i] || !(time[i + 1] > time[i]))) i++;
    window.nspgViewer.setPosition((time[i] + time[i + 1]) / 2);
    const shown = window.nspgViewer.stats().com;
    return { shown, mean: [0, 1, 2].map((a) => (com[3 * i + a] + com[3 * (i + 1) + a]) / 2), apart: Math.hypot(...[0, 1, 2].map((a) => com[3 * i + a] - com[3 * (i + 1) + a])) };
  });
  c(Math.hypot(...mid.shown.map((x, a) => x - mid.mean[a])) < 1e-5,
    `halfway between two steps the CoM is their mean (${mid.shown} vs ${mid.mean}, the steps ${mid.apart.toExponential(2)} m apart)`);

  // The keyframe ticks, at their times; a click jumps there.
  const ticks = await page.locator('#nspg-track .tick').count();
  c(ticks === keys.length, `a tick per keyframe (${ticks} of ${keys.length})`);
  c(keys[0].label === 'start' && keys[0].time === 0, 'the first keyframe is the start at 0 s');
  const w = keys.findIndex((k) => k.waypoint >= 0);
  if (w >= 0) {
    await page.locator('#nspg-track .tick').nth(w).click();
    const t = await stats(page);
    c(t.keyframe === w && Math.abs(t.position - keys[w].time) < 1e-9, 'a click on a waypoint tick goes there');
    c(t.record.includes(keys[w].kind), `the waypoint's record names its kind: ${t.record}`);
    c((await page.locator('#nspg-track .tick.waypoint').nth(0).textContent()).length === 1, 'a waypoint tick has its kind\'s letter');
  }
  await page.click('#nspg-next');
  const afterNext = await stats(page);
  c(afterNext.keyframe === (w >= 0 ? w + 1 : 1), 'next goes to the next keyframe');

  // Infeasible intervals: red on the track; inside one, the banner and the transition's record.
  const bands = await page.locator('#nspg-track .infeasible').count();
  c(bands === traj.infeasible.length, `a red band per infeasible interval (${bands})`);
  c((await page.locator('#nspg-track .split').count()) === traj.splits.length, 'a mark per split');
  if (traj.infeasible.length) {
    const [a, b] = traj.infeasible[0];
    await page.evaluate((x) => window.nspgViewer.setPosition(x), (a + b) / 2);
    let t = await stats(page);
    c(t.infeasibleShown && await page.locator('#nspg-banner').isVisible(), 'the banner shows inside an infeasible interval');
    c((await page.locator('#nspg-banner').textContent()).includes('INFEASIBLE'), 'the banner says INFEASIBLE');
    const rec = await page.locator('#nspg-transition').textContent();
    c(t.transition !== null && rec.includes('INFEASIBLE') && rec.includes('Why'), `the transition's record says why: ${rec}`);
    // Played into: the banner comes up while playing, and stays a while after a short interval
    // (it may lie between two frames).
    await page.evaluate((x) => window.nspgViewer.setPosition(x), Math.max(0, a - 0.3));
    t = await stats(page);
    c(!t.infeasibleShown, 'no banner before the interval');
    const before = t.bannersWhilePlaying;
    await pauseClock(page);
    await page.clock.fastForward(2000);  // paused, a while later: no banner of the plays above lingers
    await page.click('#nspg-play');
    // 50 ms steps of the clock up to 3 s past the interval (or the end, or the banner).
    let seen = await stats(page);
    const moves = Math.ceil((b + 3.3 - seen.position) / 0.05);
    for (let k = 0; k < moves; k++) {
      await page.clock.fastForward(50);
      seen = await stats(page);
      if (seen.bannersWhilePlaying > before || seen.position > b + 3 || !seen.playing) break;
    }
    await page.click('#nspg-play');
    c(seen.bannersWhilePlaying === before + 1 && seen.position >= a,
      `the banner comes up while playing into the interval (seen at ${seen.position.toFixed(2)} s)`);
  }
  // A feasible transition's record: duration, samples, drift, clearance, repairs.
  const ok = traj.transitions.find((x) => x.interpolated && x.feasible && x.t1 > x.t0 + 0.01);
  if (ok) {
    await page.evaluate((x) => window.nspgViewer.setPosition(x), (ok.t0 + ok.t1) / 2);
    const t = await stats(page);
    const rec = await page.locator('#nspg-transition').textContent();
    c(t.transition === ok.label && !t.infeasibleShown, `inside ${ok.label}: its record, no banner`);
    for (const word of ['feasible', 'duration', 'samples', 'worst drift', 'min clearance', 'repairs'])
      c(rec.includes(word), `the transition's record has ${word}: ${rec}`);
  }
  // A split: the next piece starts with its posture.
  if (traj.splits.length) {
    const sp = traj.splits[0];
    await page.evaluate((x) => window.nspgViewer.setPosition(x), sp.time + 1e-4);
    const t = await stats(page);
    const k = keys[t.keyframe];
    c(k.posture === sp.before, `after the split: ${k.label}`);
  }
  return n;
}
