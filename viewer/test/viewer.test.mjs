// Opens a result's viewer (DIR/index.html, from file://) in headless Chromium and checks it:
// robot, obstacles and contacts in the scene, no console error and no network request, the
// page opening on the start posture with the camera on the robot, the folding panel, then the
// timeline: for postures the slider, play and next; for a trajectory (test/trajectory-checks.mjs)
// real-time playing, the infeasible intervals, the ticks, the transition records. Saves a
// screenshot.
//
//   node test/viewer.test.mjs DIR [SCREENSHOT.png]
// DIR/result.json, when there, is compared with the page. Chromium: $CHROMIUM, else
// /usr/bin/chromium.

import assert from 'node:assert/strict';
import { existsSync, readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { pathToFileURL } from 'node:url';
import { chromium } from 'playwright-core';
import { checkTrajectory, pauseClock } from './trajectory-checks.mjs';

const args = process.argv.slice(2);
const dir = args.find((a) => !a.startsWith('--') && !a.endsWith('.png'));
const shot = args.find((a) => a.endsWith('.png'));
if (!dir) {
  console.error('usage: node test/viewer.test.mjs DIR [SCREENSHOT.png]');
  process.exit(2);
}
const index = resolve(dir, 'index.html');
for (const f of ['index.html', 'scene.js', 'nspg-viewer.js'])
  assert.ok(existsSync(resolve(dir, f)), `${f} missing in ${dir}`);
const resultFile = resolve(dir, 'result.json');
const result = existsSync(resultFile) ? JSON.parse(readFileSync(resultFile, 'utf8')) : null;

const executablePath = process.env.CHROMIUM || '/usr/bin/chromium';
const browser = await chromium.launch({
  executablePath,
  headless: true,
  args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
    '--ignore-gpu-blocklist', '--disable-dev-shm-usage'],
});
let checks = 0;
const check = (cond, msg) => { assert.ok(cond, msg); checks++; };
const stats = (page) => page.evaluate(() => window.nspgViewer.stats());

/** The camera sees the robot: its box fills a fair part of the view, around the middle. */
function framed(s, what) {
  const r = s.robotOnScreen;
  const extent = Math.max(r.width, r.height);
  check(extent > 0.25 && extent < 1.05, `${what}: the robot spans ${extent.toFixed(2)} of the view`);
  check(Math.abs(r.center[0]) < 0.3 && Math.abs(r.center[1]) < 0.3,
    `${what}: the robot is near the middle (${r.center.map((x) => x.toFixed(2))})`);
}

try {
  const page = await browser.newPage({ viewport: { width: 1400, height: 860 } });
  const errors = [];
  const requests = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', (e) => errors.push(String(e)));
  page.on('request', (r) => requests.push(r.url()));
  // Playwright's clock: it runs with the machine's until a check pauses it and moves it itself
  // (playing is checked on it, never on the wall clock; issue 22).
  await page.clock.install({ time: 0 });
  await page.goto(pathToFileURL(index).href);
  await page.waitForFunction(() => window.nspgViewer && window.nspgViewer.ready, null, { timeout: 300000 });
  await page.waitForFunction(() => window.nspgViewer.stats().framesRendered > 0, null, { timeout: 300000 });
  const s = await stats(page);
  console.log('stats', JSON.stringify(s));

  check(s.visualMeshes > 0, 'the robot has visual meshes');
  check(s.collisionMeshes > 0, 'the robot has collision shapes');
  check(s.trianglesDrawn > 1000, `something is drawn (${s.trianglesDrawn} triangles)`);
  check(errors.length === 0, 'console errors: ' + errors.join('\n'));
  const remote = requests.filter((u) => !u.startsWith('file:') && !u.startsWith('data:'));
  check(remote.length === 0, 'network requests: ' + remote.join(', '));

  // It opens on the start posture, named so, with one numbering: start, posture 1, 2, ...
  check(s.position === 0 && s.keyframe === 0, 'the page opens on the start posture');
  check(s.keyframeLabel === 'start' && s.label.includes('start'), `the label says start: ${s.label}`);
  check(!/\bstep\b/.test(s.label), `no second numbering in the label: ${s.label}`);
  framed(s, 'at the start');
  const labels = await page.evaluate(() => window.NSPG_SCENE.keyframes.map((k) => k.label));
  const firstPosture = labels.find((l) => l.startsWith('posture'));
  check(/^posture 1( |$)/.test(firstPosture), `postures count from 1: ${firstPosture}`);

  // The description panel folds away and back.
  const box = () => page.locator('#nspg-info').boundingBox();
  const open = await box();
  await page.click('#nspg-info-toggle');
  const folded = await box();
  check((await stats(page)).infoFolded && folded.height < 60 && folded.height < open.height / 2,
    `the panel folds (${open.height.toFixed(0)} → ${folded.height.toFixed(0)} px)`);
  await page.click('#nspg-info-toggle');
  check(!(await stats(page)).infoFolded, 'the panel unfolds');

  // The first posture: its contacts, cones, wrenches; its record with units.
  await page.evaluate(() => window.nspgViewer.setKeyframe(1));
  let t = await stats(page);
  const scene = await page.evaluate(() => ({
    postures: window.NSPG_SCENE.postures.map((p) => ({ stance: p.stance.length, wrenches: p.wrenches.length, clearance: p.clearance || null })),
    key1: window.NSPG_SCENE.keyframes[1],
  }));
  const p1 = scene.postures[scene.key1.posture];
  check(t.contacts === p1.stance, 'the first posture\'s contacts are shown');
  check(t.cones === p1.stance, 'a friction cone per contact');
  if (p1.wrenches) check(t.wrenchArrows >= p1.wrenches, 'a force arrow per wrench');
  check(t.contactFrames > 0, 'the robot\'s contact frames are drawn');
  check(t.record.includes('posture 1') && t.record.includes('config. norm'),
    `the record names posture 1 and the displacement's unit: ${t.record.slice(0, 200)}`);
  if (p1.clearance) {
    const c = p1.clearance;
    check(t.record.includes('clearance') && (!c.obstacle || t.record.includes(`${c.link} – ${c.obstacle}`)),
      `the posture's clearance is shown, with its link and obstacle: ${t.record}`);
  }

  // Far along, then the camera framed on the robot again (f).
  await page.evaluate(() => window.nspgViewer.setKeyframe(window.NSPG_SCENE.keyframes.length - 1));
  await page.keyboard.press('f');
  framed(await stats(page), 'after f at the last keyframe');
  await page.evaluate(() => window.nspgViewer.setKeyframe(0));
  await page.click('#nspg-frame');
  framed(await stats(page), 'after the frame button at the start');
  // With the camera following, the robot stays in view to the last keyframe.
  await page.click('#nspg-follow');
  await page.evaluate(() => window.nspgViewer.setKeyframe(window.NSPG_SCENE.keyframes.length - 1));
  t = await stats(page);
  check(t.following, 'the camera follows');
  framed(t, 'followed to the last keyframe');
  await page.click('#nspg-follow');
  await page.evaluate(() => window.nspgViewer.setKeyframe(0));
  await page.click('#nspg-frame');

  if (result) {
    const obstacles = result.environment.obstacles;
    const kind = (x) => String(x).toLowerCase().replace(/[^a-z]/g, '');
    const count = (x) => obstacles.filter((o) => kind(o.type) === x).length;
    check(s.postures === result.postures.length, 'one record per posture');
    check(s.obstacles.box === count('box'), `boxes: ${s.obstacles.box} vs ${count('box')}`);
    check(s.obstacles.halfspace === count('halfspace'), 'half-spaces');
    check(s.obstacles.mesh === count('mesh'), 'mesh obstacles');
    check(s.obstacles.pointcloud === result.environment.point_clouds.length, 'point clouds');
    if (result.environment.point_clouds.length) check(s.obstacles.points > 0, 'cloud points drawn');
  }

  if (s.mode === 'trajectory') {
    checks += await checkTrajectory(page, check);
  } else {
    if (result) check(s.keyframes === result.postures.length + 1, 'the start and each posture are keyframes');
    // The slider steps (as a person drags it), the record follows.
    const last = s.steps - 1;
    await page.locator('#nspg-slider').fill(String(last));
    t = await stats(page);
    check(t.step === last && t.keyframe === s.keyframes - 1, 'the slider reaches the last posture');
    await page.locator('#nspg-slider').fill('0');
    t = await stats(page);
    check(t.step === 0 && t.keyframe === 0, 'the slider goes back to the start');
    // The play button moves through interpolated steps.
    await page.selectOption('#nspg-speed', '0.5');  // 2 s a posture: pause comes before the end
    await pauseClock(page);
    await page.click('#nspg-play');
    // 3 s of the page's clock in 0.25 s moves (the page takes at most 0.25 s a frame).
    for (let k = 0; k < 12; k++) await page.clock.fastForward(250);
    const moved = await stats(page);
    await page.click('#nspg-play');
    t = await stats(page);
    check(moved.playing && moved.step > 3 && !t.playing && t.step === moved.step,
      `play advances (step ${moved.step} after 3 s at 0.5×), pause stops`);
    // Next-posture button.
    const before = t.keyframe;
    await page.click('#nspg-next');
    t = await stats(page);
    check(t.keyframe === Math.min(before + 1, s.keyframes - 1), 'the next button goes to the next posture');
  }

  // The collision geometry toggle.
  await page.click('#nspg-toggle-collision');
  t = await stats(page);
  check(t.collisionVisible, 'the collision toggle shows the hulls');
  await page.click('#nspg-toggle-collision');
  // A failed posture shows why; a posture in collision highlights its pairs (posture timeline:
  // every posture is a keyframe).
  if (result && s.mode === 'postures') {
    const failed = result.postures.findIndex((p) => !p.success);
    if (failed >= 0) {
      await page.evaluate((k) => window.nspgViewer.setKeyframe(k), failed + 1);
      const msg = await page.locator('#nspg-message').textContent();
      check(msg.includes(result.postures[failed].message.slice(0, 20)), 'the failure message is shown');
    }
    const colliding = result.postures.findIndex((p) => p.collisions.length > 0);
    if (colliding >= 0) {
      await page.evaluate((k) => window.nspgViewer.setKeyframe(k), colliding + 1);
      t = await stats(page);
      check(t.highlighted > 0, 'the colliding pairs are highlighted');
    }
  }
  // Screenshot of the middle keyframe.
  await page.evaluate(() => {
    window.nspgViewer.setKeyframe(Math.floor(window.NSPG_SCENE.keyframes.length / 2));
    window.nspgViewer.frameRobot();
    window.nspgViewer.render();
  });
  check(errors.length === 0, 'console errors after stepping: ' + errors.join('\n'));
  if (shot) {
    await page.screenshot({ path: shot });
    console.log('screenshot', shot);
  }
} finally {
  await browser.close();
}
console.log(`viewer test (${dir}): ${checks} checks passed`);
