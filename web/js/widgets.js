// Pieces several pages share: status badges, progress bars, notices, problem lists, sortable
// table headers.
import { h } from './dom.js';
import { progressText } from './format.js';
import { describeError } from './api.js';

// The final states of stored work (jobs, calibrations): they never change again (the server's
// engine/core/work_status.hpp).
export function isFinalStatus(status) {
  return status === 'succeeded' || status === 'failed' || status === 'cancelled';
}

export function statusBadge(status) {
  return h('span', { class: ['badge', status], dataset: { status } }, status);
}

export function progressCell(job) {
  const p = job.progress || {};
  const active = job.status === 'queued' || job.status === 'running';
  const value = job.status === 'succeeded' ? 1 : p.fraction || 0;
  const bar = h('progress', { max: '1', value: String(value), 'aria-label': `Progress of job ${job.id}` });
  bar.textContent = `${Math.round(value * 100)} %`;
  return h('div', { class: 'progress' }, bar, h('span', { class: 'progress-text' }, active || job.status === 'succeeded' ? progressText(job) : job.status));
}

export function notice(text, kind = '') {
  return h('div', { class: ['notice', kind], role: kind === 'error' ? 'alert' : 'status' }, text);
}

export function errorNotice(e) {
  const box = h('div', { class: 'notice error error-summary', role: 'alert' }, describeError(e));
  if (e && e.errors && e.errors.length) {
    box.append(h('ul', {}, e.errors.map((x) => h('li', {}, h('code', {}, x.pointer || '(document)'), ' ', x.message))));
  }
  return box;
}

// A <th> whose button toggles sorting; onSort(key) is called on click.
export function sortHeader(label, key, sort, onSort, numeric = false) {
  const active = sort.key === key;
  const th = h('th', { scope: 'col', class: numeric ? 'num' : '' },
    h('button', { type: 'button', class: 'sort', onClick: () => onSort(key) }, label));
  th.setAttribute('aria-sort', active ? (sort.desc ? 'descending' : 'ascending') : 'none');
  return th;
}
