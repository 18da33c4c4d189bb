// Opens a result's viewer (DIR/index.html, from file://) in headless Chromium and checks it:
// robot, obstacles and contacts in the scene, no console error, the slider and the play
// button step through the postures, the collision toggle; saves a screenshot.
//
//   node test/viewer.test.mjs RESULT_DIR [SCREENSHOT.png] [--expect-obstacles N]
// Chromium: $CHROMIUM, else /usr/bin/chromium.

import assert from 'node:assert/strict';
import { existsSync, readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { pathToFileURL } from 'node:url';
import { chromium } from 'playwright-core';

const args = process.argv.slice(2);
const dir = args.find((a) => !a.startsWith('--') && !a.endsWith('.png'));
const shot = args.find((a) => a.endsWith('.png'));
if (!dir) {
  console.error('usage: node test/viewer.test.mjs RESULT_DIR [SCREENSHOT.png]');
  process.exit(2);
}
const index = resolve(dir, 'index.html');
for (const f of ['index.html', 'scene.js', 'nspg-viewer.js', 'result.json'])
  assert.ok(existsSync(resolve(dir, f)), `${f} missing in ${dir}`);
const result = JSON.parse(readFileSync(resolve(dir, 'result.json'), 'utf8'));

const executablePath = process.env.CHROMIUM || '/usr/bin/chromium';
const browser = await chromium.launch({
  executablePath,
  headless: true,
  args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader',
    '--ignore-gpu-blocklist', '--disable-dev-shm-usage'],
});
let checks = 0;
const check = (cond, msg) => { assert.ok(cond, msg); checks++; };
try {
  const page = await browser.newPage({ viewport: { width: 1400, height: 860 } });
  const errors = [];
  const requests = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', (e) => errors.push(String(e)));
  page.on('request', (r) => requests.push(r.url()));
  await page.goto(pathToFileURL(index).href);
  await page.waitForFunction(() => window.nspgViewer && window.nspgViewer.ready, null, { timeout: 60000 });
  await page.waitForFunction(() => window.nspgViewer.stats().framesRendered > 0, null, { timeout: 60000 });
  const s = await page.evaluate(() => window.nspgViewer.stats());
  console.log('stats', JSON.stringify(s));

  const obstacles = result.environment.obstacles;
  const kind = (t) => String(t).toLowerCase().replace(/[^a-z]/g, '');
  const count = (t) => obstacles.filter((o) => kind(o.type) === t).length;
  check(s.visualMeshes > 0, 'the robot has visual meshes');
  check(s.collisionMeshes > 0, 'the robot has collision shapes');
  check(s.postures === result.postures.length, 'one record per posture');
  check(s.keyframes === result.postures.length + 1, 'the start and each posture are keyframes');
  check(s.obstacles.box === count('box'), `boxes: ${s.obstacles.box} vs ${count('box')}`);
  check(s.obstacles.halfspace === count('halfspace'), 'half-spaces');
  check(s.obstacles.mesh === count('mesh'), 'mesh obstacles');
  check(s.obstacles.pointcloud === result.environment.point_clouds.length, 'point clouds');
  if (result.environment.point_clouds.length) check(s.obstacles.points > 0, 'cloud points drawn');
  const p0 = result.postures[0];
  check(s.contacts === p0.stance.length, 'the first posture\'s contacts are shown');
  check(s.cones === p0.stance.length, 'a friction cone per contact');
  if (p0.wrenches.length) check(s.wrenchArrows >= p0.wrenches.length, 'a force arrow per wrench');
  check(s.contactFrames > 0, 'the robot\'s contact frames are drawn');
  check(s.trianglesDrawn > 1000, `something is drawn (${s.trianglesDrawn} triangles)`);
  check(errors.length === 0, 'console errors: ' + errors.join('\n'));
  const remote = requests.filter((u) => !u.startsWith('file:') && !u.startsWith('data:'));
  check(remote.length === 0, 'network requests: ' + remote.join(', '));

  // The slider steps (as a person drags it), the record follows.
  const last = s.steps - 1;
  await page.locator('#nspg-slider').fill(String(last));
  let t = await page.evaluate(() => window.nspgViewer.stats());
  check(t.step === last && t.keyframe === s.keyframes - 1, 'the slider reaches the last posture');
  await page.locator('#nspg-slider').fill('0');
  t = await page.evaluate(() => window.nspgViewer.stats());
  check(t.step === 0 && t.keyframe === 0, 'the slider goes back to the start');
  // The play button moves through interpolated steps.
  await page.selectOption('#nspg-speed', '0.5');  // 2 s a posture: pause comes before the end
  await page.click('#nspg-play');
  await page.waitForFunction(() => window.nspgViewer.stats().step > 3, null, { timeout: 20000 });
  await page.click('#nspg-play');
  t = await page.evaluate(() => window.nspgViewer.stats());
  check(!t.playing && t.step > 3, 'play advances, pause stops');
  // Next-posture button.
  const before = t.keyframe;
  await page.click('#nspg-next');
  t = await page.evaluate(() => window.nspgViewer.stats());
  check(t.keyframe === Math.min(before + 1, s.keyframes - 1), 'the next button goes to the next posture');
  // The collision geometry toggle.
  await page.click('#nspg-toggle-collision');
  t = await page.evaluate(() => window.nspgViewer.stats());
  check(t.collisionVisible, 'the collision toggle shows the hulls');
  await page.click('#nspg-toggle-collision');
  // A failed posture shows why; a posture in collision highlights its pairs.
  const failed = result.postures.findIndex((p) => !p.success);
  if (failed >= 0) {
    await page.evaluate((k) => window.nspgViewer.setKeyframe(k), failed + 1);
    const msg = await page.locator('#nspg-message').textContent();
    check(msg.includes(result.postures[failed].message.slice(0, 20)), 'the failure message is shown');
  }
  const colliding = result.postures.findIndex((p) => p.collisions.length > 0);
  if (colliding >= 0) {
    await page.evaluate((k) => window.nspgViewer.setKeyframe(k), colliding + 1);
    t = await page.evaluate(() => window.nspgViewer.stats());
    check(t.highlighted > 0, 'the colliding pairs are highlighted');
  }
  // Screenshot of the middle posture.
  const mid = Math.floor(result.postures.length / 2) + 1;
  await page.evaluate((k) => window.nspgViewer.setKeyframe(k), mid);
  await page.evaluate(() => window.nspgViewer.render());
  check(errors.length === 0, 'console errors after stepping: ' + errors.join('\n'));
  if (shot) {
    await page.screenshot({ path: shot });
    console.log('screenshot', shot);
  }
} finally {
  await browser.close();
}
console.log(`viewer test: ${checks} checks passed`);
