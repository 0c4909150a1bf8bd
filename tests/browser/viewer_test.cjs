// Drives the replay viewer in headless Chromium (Debian's /usr/bin/chromium via playwright-core):
// the self-contained HTML from file://, then the same recording served by `uavnav view --serve`,
// then a recording of a generated suite, whose every episode must show its own layout.
// usage: node viewer_test.cjs VIEWER.html RECORDING.json SCREENSHOT.png UAVNAV_CLI
//                             GENERATED.html GENERATED.json
// Prints one line per check and "N passed, N failed"; exits 1 on any failure.
'use strict';
const fs = require('fs');
const path = require('path');
const { spawn } = require('child_process');

const modules = process.env.UAVNAV_BROWSER_MODULES;
let chromium;
try {
  ({ chromium } = require(path.join(modules || '', 'playwright-core')));
} catch (e) {
  console.error(`viewer_test: playwright-core not found in ${modules} (scripts/test installs it: ` +
    `npm ci in <build>/browser-test): ${e.message}`);
  process.exit(1);
}

const [html, recordingPath, screenshot, cli, generatedHtml, generatedPath] = process.argv.slice(2);
const recording = JSON.parse(fs.readFileSync(recordingPath, 'utf8'));
let passed = 0;
let failed = 0;
function check(name, ok, detail = '') {
  if (ok) ++passed; else ++failed;
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${name}${detail ? `: ${detail}` : ''}`);
}

// playwright adds --headless and a fresh temporary --user-data-dir itself.
const FLAGS = ['--no-sandbox', '--disable-gpu', '--use-gl=swiftshader',
  '--enable-unsafe-swiftshader', '--disable-background-networking', '--disable-component-update',
  '--disable-sync', '--no-first-run', '--disable-quic'];

async function openPage(browser, url, errors) {
  const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
  page.on('console', (m) => { if (m.type() === 'error') errors.push(`console: ${m.text()}`); });
  page.on('pageerror', (e) => errors.push(`page error: ${e.message}`));
  // Generous caps, not measurements: a loaded 2-core machine renders slowly in swiftshader.
  page.setDefaultTimeout(180000);
  await page.goto(url, { waitUntil: 'commit' });
  await page.waitForFunction(() => window.uavnav && (window.uavnav.ready || window.uavnav.error), null, { timeout: 180000 });
  return page;
}

// The scene episode `i` of recording `rec` flew, from the file itself (docs/viewer.md: version
// 2's `scene` indexes `scenes`, -1 or version 1: the recording's scenario).
function rawScene(rec, i) {
  const e = rec.episodes[i];
  return rec.version >= 2 && e.scene >= 0 ? rec.scenes[e.scene] : rec.scenario;
}

// The first episode of another method on the same seed, in the same scene, as episode `i`, or -1.
function otherMethodSameSeed(i) {
  const e = recording.episodes[i];
  const scene = rawScene(recording, i);
  return recording.episodes.findIndex((o, j) => o.seed === e.seed && o.method !== e.method && rawScene(recording, j) === scene);
}

async function fileChecks(browser) {
  const errors = [];
  const page = await openPage(browser, `file://${path.resolve(html)}`, errors);
  check('ready from file://', await page.evaluate(() => window.uavnav.ready === true),
    await page.evaluate(() => window.uavnav.error || ''));
  check('episode count', await page.evaluate(() => window.uavnav.episodeCount()) === recording.episodes.length,
    `${await page.evaluate(() => window.uavnav.episodeCount())} vs ${recording.episodes.length}`);

  // Play advances time (frames, not a duration, are awaited).
  await page.evaluate(() => { window.uavnav.select(0); window.uavnav.play(); });
  await page.waitForFunction(() => window.uavnav.time() > 0.3, null, { timeout: 120000 }).catch(() => {});
  const t1 = await page.evaluate(() => window.uavnav.time());
  await page.evaluate(() => window.uavnav.pause());
  const t2 = await page.evaluate(() => window.uavnav.time());
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  const t3 = await page.evaluate(() => window.uavnav.time());
  check('play advances time', t1 > 0.3, `time ${t1} s`);
  check('pause stops time', t3 === t2, `${t2} then ${t3}`);

  // Seek to a recorded step lands on it, and the UAV mesh is where the recording says.
  for (const [i, k] of [[0, 0], [0, 37], [recording.episodes.length - 1, recording.episodes[recording.episodes.length - 1].steps]]) {
    const e = recording.episodes[i];
    const t = e.t[k] / 1000;
    const got = await page.evaluate(([ii, tt]) => {
      window.uavnav.select(ii);
      window.uavnav.seek(tt);
      return { step: window.uavnav.stepIndex(), time: window.uavnav.time(), p: window.uavnav.uavPosition() };
    }, [i, t]);
    check(`seek(${t}) on episode ${i} lands on step ${k}`, got.step === k && got.time === t, `step ${got.step}, time ${got.time}`);
    const want = [0, 1, 2].map((a) => e.p[3 * k + a] / 1000);
    const err = Math.max(...want.map((w, a) => Math.abs(w - got.p[a])));
    check(`UAV mesh at the recorded position (episode ${i}, step ${k})`, err < 1e-9, `${got.p} vs ${want}`);
  }

  // A method switch (same seed) changes the trail.
  const j = otherMethodSameSeed(0);
  check('the recording has a second method on seed 0', j > 0);
  if (j > 0) {
    const end = recording.episodes[0].t[Math.min(recording.episodes[0].steps, recording.episodes[j].steps)] / 1000;
    const trailA = await page.evaluate((tt) => { window.uavnav.select(0); window.uavnav.seek(tt); return window.uavnav.trail(); }, end);
    // Through the method selector, as a user does it.
    await page.selectOption('#uavnav-method', recording.episodes[j].method);
    const after = await page.evaluate((tt) => { window.uavnav.seek(tt); return { i: window.uavnav.selected(), trail: window.uavnav.trail() }; }, end);
    check('the method selector selects the other method', after.i === j, `selected ${after.i}, expected ${j}`);
    const differs = trailA.length !== after.trail.length || trailA.some((x, k) => Math.abs(x - after.trail[k]) > 1e-3);
    check('a method switch changes the trail', differs && trailA.length > 3);
    const shown = await page.evaluate(() => window.uavnav.shownMethods());
    check('several methods overlaid on one seed', shown.length >= 2, shown.join(', '));
  }

  // A method with a mission of its own (bench_small.yaml's start: / goal:) flew another scene:
  // it is drawn, and not overlaid on the file's mission (nor they on it).
  const own = recording.episodes.findIndex((e, i) => rawScene(recording, i) !== recording.scenario);
  check('the bench recording has a method with its own mission (version 2)', recording.version === 2 && own >= 0,
    `version ${recording.version}`);
  if (own >= 0) {
    const ownMethod = recording.episodes[own].method;
    await checkDrawnScene(page, recording, own, 'own mission');
    const alone = await page.evaluate((ii) => { window.uavnav.select(ii); return window.uavnav.shownMethods(); }, own);
    check('an own-mission flight is shown alone', alone.length === 1 && alone[0] === ownMethod, alone.join(', '));
    await checkDrawnScene(page, recording, 0, 'back to the file\'s mission');
    const others = await page.evaluate(() => window.uavnav.shownMethods());
    check('the file\'s mission overlays no own-mission flight', others.length >= 2 && !others.includes(ownMethod), others.join(', '));
  }

  // A supervised step shows the maneuver in the HUD.
  const sup = recording.episodes.map((e, i) => [i, e.trigger.findIndex((x) => x !== 0)]).find(([, k]) => k > 0);
  if (sup) {
    const [i, k] = sup;
    const e = recording.episodes[i];
    const hud = await page.evaluate(([ii, tt]) => { window.uavnav.select(ii); window.uavnav.seek(tt); return document.getElementById('uavnav-hud').textContent; }, [i, e.t[k] / 1000]);
    const name = recording.maneuvers[e.maneuver[k]];
    check('the HUD names the supervisor\'s maneuver', hud.includes(name), `${name} in "${hud}"`);
  }

  // The screenshot for the README: the first episode, halfway.
  await page.evaluate(() => {
    window.uavnav.select(0);
    const e = window.UAVNAV_RECORDING.episodes[0];
    window.uavnav.seek(e.t[Math.floor(e.steps * 0.6)] / 1000);
  });
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  await page.screenshot({ path: screenshot });
  check('screenshot written', fs.existsSync(screenshot) && fs.statSync(screenshot).size > 10000, screenshot);
  check('no console errors (file://)', errors.length === 0, errors.join(' | '));
  await page.close();
}

const close = (a, b) => a.length === b.length && a.every((x, k) => Math.abs(x - b[k]) < 1e-9);
const mm = (a) => a.map((x) => x / 1000);

// What the page draws for episode i against the recording's own data: the scene's name, bounds,
// start and goal; every static obstacle at its place; exactly the episode's moving ones shown.
async function checkDrawnScene(page, rec, i, label) {
  const want = rawScene(rec, i);
  const e = rec.episodes[i];
  const got = await page.evaluate((ii) => { window.uavnav.select(ii); window.uavnav.seek(0); return window.uavnav.drawnScene(); }, i);
  check(`${label}: episode ${i} draws scene ${want.name}`, got.name === want.name, got.name);
  check(`${label}: episode ${i} bounds, start and goal`,
    close(got.boundsMin, mm(want.bounds_min)) && close(got.boundsMax, mm(want.bounds_max)) &&
    close(got.start, mm(want.start)) && close(got.goal, mm(want.goal)),
    `${got.start} -> ${got.goal} in ${got.boundsMin}..${got.boundsMax}`);
  check(`${label}: episode ${i} draws its ${want.obstacles.length} obstacles`, got.obstacles.length === want.obstacles.length &&
    got.obstacles.every((o, k) => o.name === want.obstacles[k].name), `${got.obstacles.length} drawn`);
  const statics = want.obstacles.map((o, k) => [o, k]).filter(([o]) => !o.dynamic);
  check(`${label}: episode ${i}: ${statics.length} static obstacles shown where the file puts them`,
    statics.every(([o, k]) => got.obstacles[k].visible && close(got.obstacles[k].position, mm(o.position))));
  const shownMoving = got.obstacles.map((o, k) => [o, k]).filter(([o]) => o.dynamic && o.visible).map(([, k]) => k);
  check(`${label}: episode ${i}: exactly its moving obstacles shown`, JSON.stringify(shownMoving) === JSON.stringify(e.moving_obstacles),
    `${shownMoving} vs ${e.moving_obstacles}`);
  // The reference drawn: the episode's own (version 2), else the recording's on its scenario.
  const ownRef = rec.version >= 2 ? e.reference_path : [];
  const wantRef = mm(ownRef.length ? ownRef : (want === rec.scenario ? rec.reference_path : []));
  check(`${label}: episode ${i}: its reference path drawn (${wantRef.length / 3} points)`,
    got.reference.length === wantRef.length && got.reference.every((x, k) => Math.abs(x - wantRef[k]) < 1e-4));
  // At step 0 each moving one is where the recording has it.
  const m = e.moving_obstacles.length;
  check(`${label}: episode ${i}: moving obstacles at their recorded step-0 positions`,
    e.moving_obstacles.every((k, b) => close(got.obstacles[k].position, mm(e.obstacles.slice(3 * b, 3 * b + 3)))), `${m} moving`);
  return got;
}

// A generated suite's recording: each episode shows its own layout, also when picked in the UI.
async function generatedChecks(browser) {
  const rec = JSON.parse(fs.readFileSync(generatedPath, 'utf8'));
  const errors = [];
  const page = await openPage(browser, `file://${path.resolve(generatedHtml)}`, errors);
  check('generated: ready from file://', await page.evaluate(() => window.uavnav.ready === true),
    await page.evaluate(() => window.uavnav.error || ''));
  const names = new Set(rec.episodes.map((e, i) => rawScene(rec, i).name));
  check('generated: the recording holds several layouts (version 2)', rec.version === 2 && names.size >= 2,
    `version ${rec.version}, scenes ${[...names]}`);
  check('generated: the file\'s own scenario has no obstacles to show', rec.scenario.obstacles.length === 0);
  const drawn = [];
  for (let i = 0; i < rec.episodes.length; ++i) drawn.push(await checkDrawnScene(page, rec, i, 'generated'));
  check('generated: obstacles drawn for every episode', drawn.every((d) => d.obstacles.length > 0));
  check('generated: each layout\'s own reference drawn', drawn.every((d) => d.reference.length >= 6) &&
    drawn[0].reference.join() !== drawn[drawn.length - 1].reference.join());
  // Through the episode selector, as a user does it: the last episode's seed, then the first's.
  const last = rec.episodes.length - 1;
  await page.selectOption('#uavnav-episode', String(rec.episodes[last].seed));
  const picked = await page.evaluate(() => ({ i: window.uavnav.selected(), scene: window.uavnav.drawnScene().name, hud: document.getElementById('uavnav-hud').textContent }));
  check('generated: the episode selector shows the picked episode\'s layout', picked.i === last && picked.scene === rawScene(rec, last).name,
    `episode ${picked.i}, scene ${picked.scene}`);
  check('generated: the HUD names the layout', picked.hud.includes(rawScene(rec, last).name), picked.hud);
  await page.selectOption('#uavnav-episode', String(rec.episodes[0].seed));
  const back = await page.evaluate(() => window.uavnav.drawnScene().name);
  check('generated: and back to the first layout', back === rawScene(rec, 0).name, back);
  const hook = await page.evaluate((ii) => window.uavnav.episodeScene(ii), last);
  check('generated: episodeScene(i) gives the episode\'s scene', hook.name === rawScene(rec, last).name &&
    hook.obstacles === rawScene(rec, last).obstacles.length && close(hook.goal, mm(rawScene(rec, last).goal)));
  check('no console errors (generated)', errors.length === 0, errors.join(' | '));
  await page.close();
}

// `uavnav view --serve 0` on 127.0.0.1: the page fetches recording.json.
async function serveChecks(browser) {
  const server = spawn(cli, ['view', recordingPath, '--serve', '0'], { stdio: ['ignore', 'pipe', 'pipe'] });
  try {
    const url = await new Promise((resolve, reject) => {
      let out = '';
      server.stdout.on('data', (d) => {
        out += d;
        const m = out.match(/http:\/\/127\.0\.0\.1:\d+\//);
        if (m) resolve(m[0]);
      });
      server.on('exit', (code) => reject(new Error(`uavnav view --serve exited with ${code}`)));
      setTimeout(() => reject(new Error('uavnav view --serve printed no address')), 120000);
    });
    const errors = [];
    const page = await openPage(browser, url, errors);
    check('served page ready', await page.evaluate(() => window.uavnav.ready === true), url);
    check('served episode count', await page.evaluate(() => window.uavnav.episodeCount()) === recording.episodes.length);
    check('no console errors (served)', errors.length === 0, errors.join(' | '));
    await page.close();
  } catch (e) {
    check('uavnav view --serve', false, e.message);
  } finally {
    server.kill('SIGTERM');
  }
}

(async () => {
  const browser = await chromium.launch({
    executablePath: process.env.UAVNAV_CHROMIUM || '/usr/bin/chromium',
    headless: true,
    args: FLAGS,
  });
  try {
    await fileChecks(browser);
    await serveChecks(browser);
    await generatedChecks(browser);
  } finally {
    await browser.close();
  }
  console.log(`${passed} passed, ${failed} failed`);
  process.exit(failed === 0 ? 0 : 1);
})().catch((e) => {
  console.error(`viewer_test: ${e.stack || e}`);
  process.exit(1);
});
