// Calibrations: start one, follow its progress (stage, simulations done / requested so far, new
// jobs and cache hits), read its report, over /v1/calibrations. Servers without that endpoint (it
// answers 404) get an honest note instead of the page. The report is shown by its documented keys
// (verdict, gap_before, gap_after; schemas/calibration.schema.json), with the Markdown report's
// figures, links to the Markdown and to its simulation jobs, and in full as JSON.
import { api, ApiError, describeError } from '../api.js';
import { h, clear, field } from '../dom.js';
import { num, dateTime, DASH } from '../format.js';
import { poll } from '../poll.js';
import { statusBadge, progressCell, errorNotice, notice, isFinalStatus } from '../widgets.js';

function unavailable(root) {
  root.append(h('div', { class: 'notice', id: 'calibrations-unavailable', role: 'status' },
    h('p', {}, h('strong', {}, 'Calibrations are not available on this server.'),
      ' It answers 404 to GET /v1/calibrations, so this version of scree-server has no calibration service.'),
    h('p', {}, 'The calibration workflow runs from the command line for now (scree-sim calibrate); compare a job with an experiment on the ',
      h('a', { href: '#/experiments' }, 'Experiments'), ' page meanwhile.')));
}

// "signatures · 4 / 12 simulations · 12 new jobs, 0 cached"
function calibrationProgress(c) {
  const p = c.progress || {};
  const parts = [];
  if (p.stage) parts.push(p.stage);
  if (p.simulations_total !== undefined) parts.push(`${p.simulations_done ?? 0} / ${p.simulations_total} simulations`);
  if (p.jobs_submitted !== undefined) parts.push(`${p.jobs_submitted} new jobs, ${p.cache_hits ?? 0} cached`);
  return parts.join(' \u00b7 ') || DASH;
}

function verdictText(v) {
  if (!v || typeof v !== 'object') return DASH;
  const effects = Array.isArray(v.effects) && v.effects.length ? ` ${v.effects.join(', ')}` : '';
  return `${v.kind ?? DASH}${effects}`;
}

function gapRows(report) {
  const before = report.gap_before || {};
  const after = report.gap_after || {};
  const rows = [];
  for (const metric of ['w1_m', 'rmse_percent']) {
    const names = new Set([...Object.keys(before[metric] || {}), ...Object.keys(after[metric] || {})]);
    for (const n of names) rows.push([`${metric} (${n})`, (before[metric] || {})[n], (after[metric] || {})[n]]);
  }
  if ('runout_error_m' in before || 'runout_error_m' in after) rows.push(['runout_error_m', before.runout_error_m, after.runout_error_m]);
  return rows;
}

function reportView(report) {
  if (typeof report === 'string') return h('pre', { class: 'log' }, report);
  const parts = [];
  if (report.verdict) {
    const v = report.verdict;
    parts.push(h('dl', { class: 'kv' },
      h('dt', {}, 'Verdict'), h('dd', {}, String(v.kind ?? DASH)),
      h('dt', {}, 'Effects'), h('dd', {}, Array.isArray(v.effects) ? v.effects.join(', ') || DASH : JSON.stringify(v.effects ?? null)),
      h('dt', {}, 'Values'), h('dd', {}, h('code', {}, JSON.stringify(v.values ?? null)))));
  }
  const rows = gapRows(report);
  if (rows.length) {
    parts.push(h('table', {}, h('caption', {}, 'Gap to the experiment before and after'),
      h('thead', {}, h('tr', {}, h('th', { scope: 'col' }, 'Measure'), h('th', { scope: 'col', class: 'num' }, 'Before'), h('th', { scope: 'col', class: 'num' }, 'After'))),
      h('tbody', {}, rows.map(([k, b, a]) => h('tr', {}, h('th', { scope: 'row' }, k), h('td', { class: 'num' }, num(b ?? null)), h('td', { class: 'num' }, num(a ?? null)))))));
  }
  parts.push(h('details', {}, h('summary', {}, 'The whole report (JSON)'), h('pre', { class: 'log' }, JSON.stringify(report, null, 2))));
  return h('div', { class: 'report' }, parts);
}

function startForm(onStarted) {
  const text = h('textarea', { class: 'code', rows: 10, spellcheck: 'false' });
  const file = h('input', { type: 'file', accept: '.json,application/json' });
  const message = h('div', { 'aria-live': 'polite' });
  const form = h('form', { 'aria-label': 'Start a calibration' },
    field({ label: 'Calibration request (JSON)', input: text, hint: 'As this server\'s API describes it (/v1/openapi.json).' }).wrap,
    field({ label: 'Or load it from a file', input: file }).wrap,
    h('div', { class: 'actions' }, h('button', { type: 'submit' }, 'Start calibration')), message);
  file.addEventListener('change', async () => { if (file.files[0]) text.value = await file.files[0].text(); });
  form.addEventListener('submit', async (e) => {
    e.preventDefault();
    clear(message);
    let doc;
    try {
      doc = JSON.parse(text.value);
    } catch (err) {
      message.append(notice(`Not valid JSON: ${err.message}`, 'error'));
      return;
    }
    try {
      const { data } = await api.startCalibration(doc);
      onStarted(data);
    } catch (err) {
      message.append(err instanceof ApiError ? errorNotice(err) : notice(describeError(err), 'error'));
    }
  });
  return form;
}

async function renderList(root) {
  root.append(h('h1', {}, 'Calibrations'));
  let page;
  try {
    page = await api.listCalibrations({ limit: 100 });
  } catch (e) {
    if (e instanceof ApiError && e.status === 404) unavailable(root);
    else root.append(errorNotice(e));
    return null;
  }
  const items = page.items || [];
  root.append(h('div', { class: 'table-wrap' }, h('table', { id: 'calibrations-table' },
    h('thead', {}, h('tr', {}, ['Id', 'Name', 'Experiment', 'Status', 'Progress', 'Verdict', 'Created'].map((t) => h('th', { scope: 'col' }, t)))),
    h('tbody', {}, items.length ? items.map((c) => h('tr', {},
      h('td', {}, h('a', { href: `#/calibrations/${c.id}` }, String(c.id))),
      h('td', {}, c.name || DASH),
      h('td', {}, c.experiment_id ? h('a', { href: `#/experiments/${c.experiment_id}` }, String(c.experiment_id)) : DASH),
      h('td', {}, statusBadge(c.status || 'unknown')),
      h('td', {}, calibrationProgress(c)),
      h('td', {}, verdictText(c.verdict)),
      h('td', {}, dateTime(c.created_at)))) : h('tr', {}, h('td', { colspan: 7, class: 'muted' }, 'No calibrations yet.'))))),
  h('h2', {}, 'Start a calibration'), startForm((c) => { location.hash = `#/calibrations/${c.id}`; }));
  return null;
}

async function renderOne(root, id) {
  const heading = h('h1', {}, `Calibration ${id}`);
  const body = h('div');
  root.append(heading, h('p', {}, h('a', { href: '#/calibrations' }, '\u2190 All calibrations')), body);
  let reportShown = false;
  const poller = poll(async () => {
    let c;
    try {
      c = await api.calibration(id);
    } catch (e) {
      clear(body);
      if (e instanceof ApiError && e.status === 404 && !reportShown) unavailable(body);
      else body.append(errorNotice(e));
      return 5000;
    }
    if (reportShown) return undefined;
    clear(body).append(h('dl', { class: 'kv' },
      h('dt', {}, 'Status'), h('dd', {}, statusBadge(c.status || 'unknown')),
      h('dt', {}, 'Progress'), h('dd', {}, calibrationProgress(c)),
      h('dt', {}, 'Experiment'), h('dd', {}, c.experiment_id ? h('a', { href: `#/experiments/${c.experiment_id}` }, String(c.experiment_id)) : DASH),
      h('dt', {}, 'Attempts'), h('dd', {}, String(c.attempts ?? DASH)),
      h('dt', {}, 'Created'), h('dd', {}, dateTime(c.created_at)),
      h('dt', {}, 'Finished'), h('dd', {}, dateTime(c.finished_at))));
    if (c.progress) body.append(progressCell(c));
    if (c.error) body.append(h('pre', { class: 'log' }, String(c.error)));
    if (isFinalStatus(c.status)) {
      let report = c.report;
      const link = c.links && c.links.report;
      if (!report && link) {
        try { report = (await api.calibrationReport(link)).data; } catch (e) { body.append(errorNotice(e)); }
      }
      if (report) body.append(h('h2', {}, 'Report'), reportView(report));
      if (report && c.links && c.links.report_markdown) {
        const dir = c.links.self;
        body.append(h('figure', {}, h('img', { src: `${dir}/report-curves.svg`, alt: 'Cumulative curves: measured, before and after, with seed bands' })),
          h('figure', {}, h('img', { src: `${dir}/report-residual.svg`, alt: 'Whitened residual with the best candidates\' signatures' })),
          h('p', {}, h('a', { href: c.links.report_markdown }, 'Markdown report'), ' \u00b7 ',
            h('a', { href: c.links.report }, 'JSON report'), ' \u00b7 ',
            h('a', { href: `#/jobs?tag=calibration-${c.id}` }, 'the jobs it queued')));
      }
      reportShown = true;
      poller.stop();
      return undefined;
    }
    return 2000;
  }, 2000);
  return () => poller.stop();
}

export async function render(root, ctx) {
  const id = ctx.params[0];
  return id ? renderOne(root, id) : renderList(root);
}
