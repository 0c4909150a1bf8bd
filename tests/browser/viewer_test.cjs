// Drives the replay viewer in headless Chromium (Debian's /usr/bin/chromium via playwright-core):
// the self-contained HTML from file://, then the same recording served by `uavnav view --serve`.
// usage: node viewer_test.cjs VIEWER.html RECORDING.json SCREENSHOT.png UAVNAV_CLI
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

const [html, recordingPath, screenshot, cli] = process.argv.slice(2);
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

// The first episode of another method on the same seed as episode `i`, or -1.
function otherMethodSameSeed(i) {
  const e = recording.episodes[i];
  return recording.episodes.findIndex((o) => o.seed === e.seed && o.method !== e.method);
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
  } finally {
    await browser.close();
  }
  console.log(`${passed} passed, ${failed} failed`);
  process.exit(failed === 0 ? 0 : 1);
})().catch((e) => {
  console.error(`viewer_test: ${e.stack || e}`);
  process.exit(1);
});
