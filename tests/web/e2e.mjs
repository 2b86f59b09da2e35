#!/usr/bin/env node
// End-to-end test of the web front-end in headless Chromium (Debian's chromium, driven by
// playwright-core) against a real scree-server on port 0 with a temporary database:
// upload an experiment, submit a short quick job from the form (after seeing a validation error
// for a bad field), watch it finish, check the plotted curves, overlay the experiment, start a
// small calibration on a reduced flume from the Calibrations form and read its report, visit every
// page and save a screenshot of each.
//
//   node tests/web/e2e.mjs --server PATH/scree-server --sim PATH/scree-sim [--out DIR] [--modules DIR]
//
// Screenshots go to --out, else $SCREE_WEB_TEST_OUTPUT, else build/test-output/web. playwright-core
// comes from --modules (a folder where web/package-lock.json was installed with npm ci; ctest's
// web_npm_ci makes one in the build tree), else web/node_modules. Chromium is $SCREE_CHROMIUM or
// /usr/bin/chromium. A missing dependency fails the test with what to install.
import { spawn } from 'node:child_process';
import { createRequire } from 'node:module';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const HERE = path.dirname(fileURLToPath(import.meta.url));
const REPO = path.resolve(HERE, '..', '..');
const WEB = path.join(REPO, 'web');
const TOTAL_BUDGET_MS = 115_000;   // ctest's limit is 120 s; leave time to clean up
const JOB_TIMEOUT_MS = 75_000;     // a 0.3 s quick run on a loaded 2-core machine
const STEP_TIMEOUT_MS = 20_000;

function arg(name) {
  const i = process.argv.indexOf(name);
  return i > 0 ? process.argv[i + 1] : undefined;
}

function fail(message) {
  console.error(`web_e2e: FAIL: ${message}`);
  process.exit(1);
}

const serverPath = arg('--server') || process.env.SCREE_SERVER;
const simPath = arg('--sim') || process.env.SCREE_SIM;
const outDir = path.resolve(arg('--out') || process.env.SCREE_WEB_TEST_OUTPUT || path.join(REPO, 'build', 'test-output', 'web'));
const chromiumPath = process.env.SCREE_CHROMIUM || '/usr/bin/chromium';
const modulesDir = path.resolve(arg('--modules') || WEB);

if (!serverPath || !fs.existsSync(serverPath)) fail(`scree-server not found (${serverPath}); pass --server PATH`);
if (!simPath || !fs.existsSync(simPath)) fail(`scree-sim not found (${simPath}); pass --sim PATH`);
if (!fs.existsSync(chromiumPath)) {
  fail(`Chromium not found at ${chromiumPath}: install Debian's chromium (apt-get install chromium; deploy/install-deps.sh does) or set SCREE_CHROMIUM`);
}
let chromium;
try {
  ({ chromium } = createRequire(path.join(modulesDir, 'package.json'))('playwright-core'));
} catch (e) {
  fail(`playwright-core is not installed in ${modulesDir}/node_modules (${e.code || e.message}): run "npm ci" there (ctest's web_npm_ci does; it needs npm and the registry or its cache)`);
}

const started = Date.now();
let step = 'start';
const log = (m) => console.log(`[${((Date.now() - started) / 1000).toFixed(1)} s] ${m}`);
function begin(name) {
  step = name;
  log(name);
}

const budget = setTimeout(() => {
  console.error(`web_e2e: FAIL: over ${TOTAL_BUDGET_MS / 1000} s, during step "${step}"`);
  cleanup().finally(() => process.exit(1));
}, TOTAL_BUDGET_MS);

const tmp = fs.mkdtempSync(path.join(os.tmpdir(), 'scree-web-e2e-'));
let server = null;
let serverLog = '';
let browser = null;

async function cleanup() {
  if (browser) await browser.close().catch(() => {});
  browser = null;
  if (server && server.exitCode === null) {
    server.kill('SIGTERM');
    await new Promise((r) => { server.once('exit', r); setTimeout(r, 5000); });
  }
  fs.rmSync(tmp, { recursive: true, force: true });
}

function startServer() {
  return new Promise((resolve, reject) => {
    server = spawn(serverPath, ['--db', path.join(tmp, 'scree.db'), '--listen', '127.0.0.1:0', '--workers', '1',
      '--threads-per-job', '1', '--sim', simPath], { stdio: ['ignore', 'pipe', 'pipe'] });
    const timer = setTimeout(() => reject(new Error(`scree-server printed no listening line in 30 s:\n${serverLog}`)), 30_000);
    let out = '';
    server.stdout.on('data', (d) => {
      out += d;
      const m = out.match(/listening on (http:\/\/\S+)/);
      if (m) { clearTimeout(timer); resolve(m[1]); }
    });
    server.stderr.on('data', (d) => { serverLog += d; });
    server.on('exit', (code) => { clearTimeout(timer); reject(new Error(`scree-server exited (${code}):\n${serverLog}`)); });
  });
}

// A reduced flume that runs in about a second (a few hundred grains) and a made-up deposit for it.
function reducedFlume() {
  return {
    name: 'reduced-flume',
    flume: {
      width_m: 0.1, side_wall_height_m: 0.12,
      segments: [{ length_m: 0.3, angle_deg: 32 }, { length_m: 1.0, angle_deg: 0 }],
      tank: { length_m: 0.1, wall_height_m: 0.2 }, base: { kind: 'flat' },
    },
    material: { youngs_modulus_pa: 5e6, poisson_ratio: 0.25 },
    species: [{ name: 'grains', mass_kg: 0.5, diameter_min_m: 0.012, diameter_max_m: 0.016 }],
    contact: { rolling_model: 'none', flow_base: { friction: 0.45 } },
    run: { end_time_s: 1.2, output_interval_s: 0.25, settle_max_time_s: 0.25, at_rest: { max_speed_m_s: 0.03, hold_s: 0.1, min_time_s: 0.3 } },
    observables: { deposit_bin_width_m: 0.025 },
  };
}

function reducedExperiment(spec) {
  const curve = [0, 10, 35, 60, 80, 92, 100, 100];
  return {
    name: 'reduced flume, made-up deposit', lab: 'e2e lab', date: '2024-05-01', flume: spec.flume, species: spec.species,
    deposit: { x_m: [-0.1, 0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6], cumulative_percent: { all: curve, grains: curve } },
    runout_m: 0.5,
  };
}

function experimentDoc() {
  const spec = JSON.parse(fs.readFileSync(path.join(REPO, 'examples', 'quick', 'phi_33.json'), 'utf8'));
  return {
    name: 'web e2e flume run', lab: 'e2e lab', date: '2024-05-01', flume: spec.flume, species: spec.species,
    deposit: {
      x_m: [-1.2, -0.9, -0.6, -0.3, 0.0, 0.3, 0.6],
      cumulative_percent: {
        all: [2, 10, 30, 60, 85, 97, 100],
        large: [0, 4, 15, 40, 75, 95, 100],
        small: [3, 13, 37, 70, 90, 98, 100],
      },
    },
    runout_m: 0.55,
    notes: 'synthetic data for the end-to-end test',
  };
}

async function shot(page, name, { fullPage = true } = {}) {
  const file = path.join(outDir, `${name}.png`);
  await page.screenshot({ path: file, fullPage });
  log(`  screenshot ${file}`);
}

async function setField(page, pointer, value) {
  const input = page.locator(`[data-pointer="${pointer}"]`);
  await input.fill(String(value));
}

async function waitValid(page) {
  await page.waitForSelector('#validation-summary [data-state="valid"]', { timeout: STEP_TIMEOUT_MS });
}

// Number of points drawn by the paths and point groups matching `selector`.
async function pointsDrawn(page, selector) {
  return page.$$eval(selector, (els) => els.reduce((n, el) => n + Number(el.getAttribute('data-points') || 0), 0));
}

async function expectPoints(page, selector, least, what) {
  await page.waitForFunction(([sel, n]) => [...document.querySelectorAll(sel)]
    .reduce((sum, el) => sum + Number(el.getAttribute('data-points') || 0), 0) >= n, [selector, least], { timeout: STEP_TIMEOUT_MS });
  const n = await pointsDrawn(page, selector);
  log(`  ${what}: ${n} points`);
}

async function main() {
  fs.mkdirSync(outDir, { recursive: true });
  begin('start scree-server');
  const base = await startServer();
  log(`  ${base}`);

  begin('start chromium');
  const args = ['--disable-dev-shm-usage', '--disable-gpu'];
  if (process.getuid && process.getuid() === 0) args.push('--no-sandbox');  // Chromium's sandbox refuses root
  browser = await chromium.launch({ executablePath: chromiumPath, headless: true, args, timeout: 60_000 });
  const page = await browser.newPage({ viewport: { width: 1280, height: 900 } });
  page.setDefaultTimeout(STEP_TIMEOUT_MS);
  const pageErrors = [];
  page.on('pageerror', (e) => pageErrors.push(`page error: ${e.message}`));
  page.on('console', (m) => {
    // Chromium logs every non-2xx fetch ("Failed to load resource"); the 404/422 ones are expected.
    if (m.type() === 'error' && !m.text().startsWith('Failed to load resource')) pageErrors.push(`console: ${m.text()}`);
  });
  page.on('requestfailed', (r) => {
    // ERR_ABORTED: a check superseded by the next keystroke, or a poll cut off by a navigation.
    const why = r.failure()?.errorText || '';
    if (!why.includes('ERR_ABORTED')) pageErrors.push(`request failed: ${r.url()} ${why}`);
  });
  const external = [];
  page.on('request', (r) => { if (!r.url().startsWith(base) && !r.url().startsWith('data:') && !r.url().startsWith('blob:')) external.push(r.url()); });

  begin('jobs page (empty); keyboard: focus on the heading, skip link first');
  await page.goto(`${base}/`);
  await page.waitForSelector('#jobs-table');
  await page.waitForFunction(() => document.activeElement && document.activeElement.tagName === 'H1');
  await page.keyboard.press('Tab');
  const next = await page.evaluate(() => document.activeElement.textContent.trim());
  if (next !== 'Submit a job') throw new Error(`Tab from the heading went to "${next}", not the page's first control`);
  const first = await page.evaluate(() => document.querySelector('a[href], button, input, select, textarea').textContent.trim());
  if (first !== 'Skip to content') throw new Error(`the first focusable element is "${first}", not the skip link`);
  await page.focus('a.skip-link');
  await page.keyboard.press('Enter');
  if (await page.evaluate(() => document.activeElement.id) !== 'main') throw new Error('the skip link does not move focus to the content');

  begin('experiments: upload one');
  await page.goto(`${base}/#/experiments`);
  await page.setInputFiles('#experiment-file', {
    name: 'experiment.json', mimeType: 'application/json', buffer: Buffer.from(JSON.stringify(experimentDoc())),
  });
  await page.click('form[aria-label="Upload an experiment"] button[type="submit"]');
  await page.waitForSelector('#upload-message .notice.ok');
  await page.waitForSelector('#experiments-table a[href="#/experiments/1"]');

  begin('submit: the form starts from an example and the server accepts it');
  await page.goto(`${base}/#/submit`);
  await page.waitForSelector('[data-pointer="/run/end_time_s"]');
  await waitValid(page);
  const unlabelled = await page.$$eval('form[aria-label="Job spec"] input, form[aria-label="Job spec"] select, form[aria-label="Job spec"] textarea',
    (els) => els.filter((el) => !(el.labels && el.labels.length) && !el.getAttribute('aria-label')).map((el) => el.outerHTML.slice(0, 80)));
  if (unlabelled.length) throw new Error(`form controls without a label: ${unlabelled.join(' | ')}`);

  begin('submit: a bad field shows the server\'s message next to it');
  await setField(page, '/species/0/diameter_min_m', 0.09);
  const bad = page.locator('[data-pointer="/species/0/diameter_min_m"][aria-invalid="true"]');
  await bad.waitFor();
  const message = await page.locator(`#${await bad.getAttribute('id')}-error`).textContent();
  if (!message || !/diameter/.test(message)) throw new Error(`no server message at the bad field (got "${message}")`);
  log(`  message: ${message}`);
  await page.waitForSelector('#validation-summary li[data-problem="/species/0/diameter_min_m"]');
  await bad.scrollIntoViewIfNeeded();
  await shot(page, 'submit-invalid', { fullPage: false });  // the sticky problem list shows at the bottom
  await setField(page, '/species/0/diameter_min_m', 0.04);
  await waitValid(page);

  begin('submit: grains as clumps of the library, accepted by the server, then spheres again');
  const shape = '[data-pointer="/species/0/shape/clump"]';
  await page.selectOption(shape, 'angular');
  await waitValid(page);
  const shaped = await page.evaluate(() => document.querySelector('[data-pointer="/species/0/shape/clump"]').value);
  if (shaped !== 'angular') throw new Error(`the shape select shows "${shaped}"`);
  await page.selectOption(shape, '');
  await waitValid(page);

  begin('submit: a short run (0.3 s flow, 0.2 s settling)');
  await setField(page, '/name', 'web-e2e-quick');
  await setField(page, '/run/end_time_s', 0.3);
  await setField(page, '/run/settle_max_time_s', 0.2);
  await waitValid(page);
  await shot(page, 'submit');
  await page.click('form[aria-label="Job spec"] button[type="submit"]');
  await page.waitForURL(/#\/jobs\/\d+/);
  const jobId = page.url().match(/#\/jobs\/(\d+)/)[1];
  log(`  job ${jobId}`);

  begin(`job ${jobId}: wait until it has succeeded`);
  await page.waitForFunction(() => {
    const s = document.querySelector('#job-status [data-status]');
    return s && ['succeeded', 'failed', 'cancelled'].includes(s.dataset.status);
  }, null, { timeout: JOB_TIMEOUT_MS, polling: 250 });
  const status = await page.getAttribute('#job-status [data-status]', 'data-status');
  if (status !== 'succeeded') throw new Error(`job ${jobId} ended ${status}: ${await page.textContent('#job-head')}`);

  begin('job page: the curves are drawn');
  await expectPoints(page, '[data-chart="cumulative"] path.series', 3, 'cumulative curves');
  const curves = await page.$$eval('[data-chart="cumulative"] path.series', (els) => els.map((e) => e.dataset.series));
  for (const want of ['all (simulated)', 'large (simulated)', 'small (simulated)']) {
    if (!curves.includes(want)) throw new Error(`cumulative chart lacks "${want}" (has ${curves.join(', ')})`);
  }
  await expectPoints(page, '[data-chart="kinetic-energy"] path.series', 2, 'kinetic energy');
  await expectPoints(page, '[data-chart="coordination"] path.series', 2, 'coordination number');
  await expectPoints(page, '[data-chart="front"] path.series', 2, 'front');
  await expectPoints(page, '[data-chart="deposit-mass"] .bars', 1, 'deposit bars');
  await expectPoints(page, '[data-chart="flume"] path.bed', 3, 'flume profile');
  await expectPoints(page, '[data-chart="station-depth"] path.series', 1, 'station depth');
  const summary = await page.$eval('#runout-summary', (el) => el.textContent);
  if (!summary.includes('Angle of reach H/L') || !summary.includes('Corominas (1996)')) {
    throw new Error(`the runout summary lacks the angle of reach: ${summary}`);
  }

  begin('job page: overlay the experiment');
  await page.selectOption('#overlay-experiment', '1');
  await page.waitForSelector('#gap-table tbody tr');
  await expectPoints(page, '[data-chart="cumulative"] g.points', 7, 'measured points overlaid');
  const gapRows = await page.$$eval('#gap-table tbody tr th', (els) => els.map((e) => e.textContent));
  log(`  gap table rows: ${gapRows.join(', ')}`);
  if (!gapRows.includes('all')) throw new Error('the gap table has no row for all grains');
  await shot(page, 'job');

  begin('hazard fields and loads: a job with observables.hazard_fields and a barrier, submitted through the API');
  const hazardId = await page.evaluate(async () => {
    const spec = {
      name: 'web-e2e-hazard',
      flume: { width_m: 0.12, side_wall_height_m: 0.15, segments: [{ length_m: 0.3, angle_deg: 35 }, { length_m: 0.5, angle_deg: 0 }],
        tank: { length_m: 0.12, wall_height_m: 0.25 }, base: { kind: 'flat' },
        meshes: [{ name: 'dam', role: 'barrier', vertices_m: [[0.05, -0.07, -0.01], [0.05, 0.07, -0.01], [0.05, 0.07, 0.2], [0.05, -0.07, 0.2]], triangles: [[0, 1, 2], [0, 2, 3]] }] },
      material: { youngs_modulus_pa: 1e7 },
      species: [{ name: 'small', mass_kg: 0.3, diameter_min_m: 0.015, diameter_max_m: 0.02 }],
      run: { end_time_s: 0.6, output_interval_s: 0.1, settle_max_time_s: 0.2 },
      observables: { hazard_fields: { cell_size_m: 0.02 } },
    };
    const r = await fetch('/v1/jobs', { method: 'POST', headers: { 'Content-Type': 'application/json' }, body: JSON.stringify(spec) });
    const body = await r.json();
    if (r.status !== 202) throw new Error(`POST /v1/jobs answered ${r.status}: ${JSON.stringify(body)}`);
    return body.id;
  });
  await page.goto(`${base}/#/jobs/${hazardId}`);
  await page.waitForFunction(() => {
    const s = document.querySelector('#job-status [data-status]');
    return s && ['succeeded', 'failed', 'cancelled'].includes(s.dataset.status);
  }, null, { timeout: JOB_TIMEOUT_MS, polling: 250 });
  await expectPoints(page, '[data-chart="map-max_depth_m"] svg', 10, 'cells of the maximum depth map');
  await page.selectOption('#hazard-field', 'arrival_time_s');
  await expectPoints(page, '[data-chart="map-arrival_time_s"] svg', 10, 'cells of the arrival map');
  await expectPoints(page, '[data-chart="load-dam"] path.series', 2, 'barrier load');
  const tif = await page.evaluate(async (id) => {
    const r = await fetch(`/v1/jobs/${id}/result/fields/max_depth_m.tif`);
    const b = new Uint8Array(await r.arrayBuffer());
    return { status: r.status, type: r.headers.get('content-type'), magic: [...b.slice(0, 4)] };
  }, hazardId);
  if (tif.status !== 200 || !tif.type.startsWith('image/tiff') || tif.magic.join(',') !== '73,73,42,0')
    throw new Error(`the GeoTIFF link answered ${JSON.stringify(tif)}`);
  await shot(page, 'job-hazard');

  begin('jobs page lists the job as succeeded');
  await page.goto(`${base}/#/jobs`);
  await page.waitForSelector(`#jobs-table tr[data-job-id="${jobId}"] [data-status="succeeded"]`);
  await shot(page, 'jobs');

  begin('runout table: the job, sortable');
  await page.goto(`${base}/#/runout`);
  await page.waitForSelector(`#runout-table a[href="#/jobs/${jobId}"]`);
  await page.click('#runout-table th[data-key="front_x_m"] button');
  await page.waitForSelector('#runout-table th[data-key="front_x_m"][aria-sort="ascending"]');
  await expectPoints(page, '[data-chart="runout-vs-fraction"] g.points', 1, 'runout against fraction');
  await shot(page, 'runout');

  begin('experiment page: compare with the job');
  await page.goto(`${base}/#/experiments/1`);
  await expectPoints(page, '[data-chart="measured"] path.series', 7, 'measured curves');
  await page.selectOption('#compare-job', jobId);
  await page.waitForSelector('#compare-out #gap-table tbody tr');
  await shot(page, 'experiment');
  await page.goto(`${base}/#/experiments`);
  await page.waitForSelector('#experiments-table a[href="#/experiments/1"]');
  await shot(page, 'experiments');

  begin('calibrations page: the service or an honest note');
  await page.goto(`${base}/#/calibrations`);
  await page.waitForSelector('#calibrations-unavailable, #calibrations-table');
  await shot(page, 'calibrations');

  begin('calibrations: start a small one on a reduced flume from the form, follow it, read the report');
  const reduced = reducedFlume();
  const stored = await fetch(`${base}/v1/experiments`, {
    method: 'POST', headers: { 'Content-Type': 'application/json' }, body: JSON.stringify(reducedExperiment(reduced)),
  });
  if (stored.status !== 201) throw new Error(`reduced-flume experiment not stored: ${stored.status} ${await stored.text()}`);
  const experimentId = (await stored.json()).id;
  await page.fill('form[aria-label="Start a calibration"] textarea', JSON.stringify({
    experiment_id: experimentId, base: reduced, candidates: ['rolling_resistance'], seeds: 2,
    probe_multiples: [3], design_levels: 2, existing_levels: 1,
  }));
  await page.click('form[aria-label="Start a calibration"] button[type="submit"]');
  await page.waitForFunction(() => /^#\/calibrations\/\d+$/.test(location.hash));
  await page.waitForSelector('img[src$="/report-curves.svg"]', { timeout: JOB_TIMEOUT_MS });
  await page.waitForSelector('a[href$="/report.md"]');
  const verdict = await page.$eval('.report dl.kv dd', (el) => el.textContent.trim());
  if (!['named', 'ambiguous', 'unexplained', 'no_discrepancy', 'calibration_drift'].includes(verdict)) {
    throw new Error(`the report shows no verdict kind ("${verdict}")`);
  }
  log(`  verdict ${verdict}`);
  await shot(page, 'calibration');

  if (external.length) throw new Error(`requests outside the server: ${external.join(', ')}`);
  if (pageErrors.length) throw new Error(`errors in the page:\n  ${pageErrors.join('\n  ')}`);
}

try {
  await main();
  await cleanup();
  clearTimeout(budget);
  log(`web_e2e: PASS; screenshots in ${outDir}`);
} catch (e) {
  console.error(`web_e2e: FAIL in step "${step}": ${e.message}`);
  if (browser) {
    const pages = browser.contexts().flatMap((c) => c.pages());
    if (pages[0]) await pages[0].screenshot({ path: path.join(outDir, 'failure.png'), fullPage: true }).catch(() => {});
  }
  if (serverLog) console.error(`--- scree-server log ---\n${serverLog.slice(-4000)}`);
  await cleanup();
  clearTimeout(budget);
  process.exit(1);
}
