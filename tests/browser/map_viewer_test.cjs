// The replay viewer on a scenario with map files (docs/map_files.md): the self-contained HTML of
// a recording of configs/scenarios/map_files_example.yaml opens in headless Chromium without an
// error, shows every obstacle (voxel chunks and mesh chunks drawn as geometry with triangles),
// and saves a screenshot.
// usage: node map_viewer_test.cjs MAP.html MAP.json SCREENSHOT.png
'use strict';
const fs = require('fs');
const path = require('path');

const { chromium } = require(path.join(process.env.UAVNAV_BROWSER_MODULES || '', 'playwright-core'));
const [html, recordingPath, screenshot] = process.argv.slice(2);
const recording = JSON.parse(fs.readFileSync(recordingPath, 'utf8'));
let passed = 0;
let failed = 0;
function check(name, ok, detail = '') {
  if (ok) ++passed; else ++failed;
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${name}${detail ? `: ${detail}` : ''}`);
}

(async () => {
  const browser = await chromium.launch({
    executablePath: process.env.UAVNAV_CHROMIUM || '/usr/bin/chromium',
    args: ['--no-sandbox', '--disable-gpu', '--use-gl=swiftshader', '--enable-unsafe-swiftshader'],
  });
  const errors = [];
  const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
  page.on('console', (m) => { if (m.type() === 'error') errors.push(`console: ${m.text()}`); });
  page.on('pageerror', (e) => errors.push(`page error: ${e.message}`));
  page.setDefaultTimeout(180000);
  await page.goto(`file://${path.resolve(html)}`, { waitUntil: 'commit' });
  await page.waitForFunction(() => window.uavnav && (window.uavnav.ready || window.uavnav.error), null, { timeout: 180000 });
  check('viewer ready', await page.evaluate(() => window.uavnav.ready), String(await page.evaluate(() => window.uavnav.error)));
  const shapes = recording.scenario.obstacles.map((o) => o.shape);
  check('the recording holds voxel and mesh chunks', shapes.includes('voxels') && shapes.includes('mesh'), shapes.join(','));
  // Every map chunk drawn whole: 12 triangles a box of a voxel chunk, a mesh chunk's triangles.
  const drawn = (await page.evaluate(() => window.uavnav.drawnScene())).obstacles;
  let expected = 0;
  let got = 0;
  recording.scenario.obstacles.forEach((o, i) => {
    if (o.shape !== 'voxels' && o.shape !== 'mesh') return;
    const want = o.shape === 'voxels' ? 12 * (o.boxes.length / 6) : o.triangles.length / 3;
    expected += want;
    got += drawn[i].triangles;
    if (drawn[i].triangles !== want || !drawn[i].visible) check(`${o.name} drawn`, false, `${drawn[i].triangles} of ${want} triangles`);
  });
  check('map chunks drawn with all their triangles', expected > 0 && got === expected, `${got} of ${expected}`);
  await page.evaluate(() => window.uavnav.seek(5));
  await page.screenshot({ path: screenshot });
  check('no page errors', errors.length === 0, errors.join(' | '));
  await browser.close();
  console.log(`${passed} passed, ${failed} failed`);
  process.exit(failed ? 1 : 0);
})().catch((e) => { console.error(e); process.exit(1); });
