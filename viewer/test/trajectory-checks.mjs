// The trajectory timeline of an open viewer page (viewer.test.mjs): real-time playing at 1×
// and 2×, the keyframe ticks (the start, postures, waypoints by kind) and jumping to them, the
// infeasible intervals red on the track with a banner while the playhead is in one (also when
// played into), the splits, and the transition's record.

const stats = (page) => page.evaluate(() => window.nspgViewer.stats());
const sleep = (ms) => new Promise((ok) => setTimeout(ok, ms));

/**
 * Plays at `speed` from `from` for about `ms`, the robot's meshes hidden (the clock is tested,
 * not the renderer). `rate`: trajectory seconds per second of the page's clock between play()
 * and the frame that placed the position shown; `moved` and `wall`: up to the stats read.
 */
async function played(page, from, speed, ms) {
  const frames0 = (await stats(page)).framesRendered;
  const t0 = await page.evaluate(([p, v]) => {
    window.nspgViewer.setVisible('visual', false);
    window.nspgViewer.setPosition(p);
    window.nspgViewer.setSpeed(v);
    window.nspgViewer.play();
    return performance.now();
  }, [from, speed]);
  await sleep(ms);
  const s = await page.evaluate(() => ({ ...window.nspgViewer.stats(), now: performance.now() }));
  await page.evaluate(() => { window.nspgViewer.pause(); window.nspgViewer.setVisible('visual', true); });
  const moved = s.position - from;
  return {
    rate: moved / ((s.shownAt - s.playStart) / 1000), moved, wall: (s.now - t0) / 1000,
    frames: s.framesRendered - frames0, playing: s.playing,
  };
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

  // Real time: the position follows the wall clock at the speed chosen, however few frames the
  // (software) renderer manages; after ~2.5 s at 1× the playhead moved about as much (less at
  // most a frame's lag).
  const one = await played(page, 0, 1, 2500);
  console.log('played at 1×', JSON.stringify(one));
  c(one.playing && one.frames >= 2, `still playing after 2.5 s, frames drawn (${one.frames})`);
  c(Math.abs(one.rate - 1) < 0.05, `1×: ${one.rate.toFixed(3)} trajectory s per s`);
  c(one.moved > 0.5 * one.wall && one.moved < 2 * one.wall,
    `1×: ${one.moved.toFixed(2)} s of trajectory in ${one.wall.toFixed(2)} s of wall clock`);
  c(/ s · /.test((await stats(page)).label), 'the label gives the time in s');
  const two = await played(page, 0, 2, 1500);
  console.log('played at 2×', JSON.stringify(two));
  c(Math.abs(two.rate - 2) < 0.1, `2×: ${two.rate.toFixed(3)} trajectory s per s`);
  c(two.moved > 0.5 * two.wall && two.moved < 4 * two.wall, `2×: ${two.moved.toFixed(2)} s in ${two.wall.toFixed(2)} s`);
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
    await page.click('#nspg-play');
    const seen = await (await page.waitForFunction(([n, end]) => {
      const x = window.nspgViewer.stats();
      return (x.bannersWhilePlaying > n || x.position > end || !x.playing) && x;
    }, [before, b + 3], { timeout: 30000, polling: 100 })).jsonValue();
    await page.click('#nspg-play');
    c(seen.bannersWhilePlaying === before + 1 && seen.position > a,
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
