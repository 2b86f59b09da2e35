// The job spec form: the common fields of a spec (flume, material, species, contact, run,
// observables), each bound to its JSON pointer in one spec object that the form edits in place
// (fields the form does not show are kept). Hints and choices come from the server's job schema.
// Every control carries data-pointer, every repeated group data-pointer-group, so the server's
// 422 pointers land next to the field they name.
import { h, field } from './dom.js';
import { getAt, setAt, schemaAt } from './pointer.js';

const KINDS = [
  ['flow_flow', 'Grain\u2013grain'],
  ['flow_base', 'Grain\u2013base'],
  ['flow_wall', 'Grain\u2013wall'],
];

function firstSentence(text) {
  if (!text) return '';
  const end = text.search(/\.\s/);
  return end > 0 ? text.slice(0, end + 1) : text;
}

function parseList(text, numeric) {
  if (!text.trim()) return [];
  return text.split(',').map((x) => x.trim()).filter((x) => x !== '').map((x) => {
    if (!numeric) return x;
    const n = Number(x);
    return Number.isFinite(n) ? n : x;  // not a number: sent as typed, so the server names it
  });
}

/**
 * buildSpecForm(spec, schema, onChange): returns {element, control(pointer), group(pointer)}.
 * onChange(kind) is called after an edit: 'value' for a field, 'structure' after adding or removing
 * a segment or species (the caller rebuilds the form).
 */
export function buildSpecForm(spec, schema, onChange) {
  const controls = new Map();
  const groups = new Map();

  const hintFor = (pointer) => firstSentence(schema ? (schemaAt(schema, pointer) || {}).description : '');
  const defaultFor = (pointer) => (schema ? (schemaAt(schema, pointer) || {}).default : undefined);

  function register(pointer, input, error) {
    input.dataset.pointer = pointer;
    controls.set(pointer, { input, error });
  }

  function numberField(pointer, label, { integer = false } = {}) {
    const value = getAt(spec, pointer);
    const dflt = defaultFor(pointer);
    const input = h('input', {
      type: 'number', step: integer ? '1' : 'any', inputmode: 'decimal',
      value: typeof value === 'number' ? String(value) : '',
      placeholder: dflt !== undefined ? String(dflt) : '',
    });
    input.addEventListener('input', () => {
      const text = input.value.trim();
      if (text === '') {
        // Empty: either really empty or not a number; leave it out so the server's default or
        // its "required" message applies, unless the browser holds unparsable text.
        setAt(spec, pointer, input.validity.badInput ? 'not a number' : undefined);
      } else {
        setAt(spec, pointer, Number(text));
      }
      onChange('value');
    });
    const f = field({ label, input, hint: hintFor(pointer) });
    register(pointer, input, f.error);
    return f.wrap;
  }

  function textField(pointer, label, { list = false, numeric = false } = {}) {
    const value = getAt(spec, pointer);
    const input = h('input', {
      type: 'text', autocomplete: 'off', spellcheck: 'false',
      value: Array.isArray(value) ? value.join(', ') : value ?? '',
    });
    input.addEventListener('input', () => {
      const text = input.value;
      if (list) setAt(spec, pointer, parseList(text, numeric));
      else setAt(spec, pointer, text === '' ? undefined : text);
      onChange('value');
    });
    const f = field({ label, input, hint: hintFor(pointer) + (list ? ' Comma-separated.' : '') });
    register(pointer, input, f.error);
    return f.wrap;
  }

  function selectField(pointer, label) {
    const node = schema ? schemaAt(schema, pointer) : null;
    const value = getAt(spec, pointer);
    const choices = (node && node.enum) || (value !== undefined ? [value] : []);
    const dflt = node ? node.default : undefined;
    const input = h('select', {},
      h('option', { value: '', selected: value === undefined }, dflt !== undefined ? `default (${dflt})` : 'default'),
      choices.map((c) => h('option', { value: c, selected: c === value }, c)));
    input.addEventListener('change', () => {
      setAt(spec, pointer, input.value === '' ? undefined : input.value);
      onChange('value');
    });
    const f = field({ label, input, hint: hintFor(pointer) });
    register(pointer, input, f.error);
    return f.wrap;
  }

  // A species' grain shape: spheres (no shape), a clump of the library, or (kept as it is) spheres
  // of the spec's own. Bound to <species>/shape/clump for the server's error pointers.
  function shapeField(speciesPointer) {
    const pointer = `${speciesPointer}/shape/clump`;
    const node = schema ? schemaAt(schema, pointer) : null;
    const shape = getAt(spec, `${speciesPointer}/shape`);
    const own = shape && Array.isArray(shape.spheres);
    const value = shape && typeof shape.clump === 'string' ? shape.clump : undefined;
    const choices = (node && node.enum) || (value !== undefined ? [value] : []);
    const input = h('select', {},
      h('option', { value: '', selected: !shape }, 'spheres'),
      own ? h('option', { value: '__own__', selected: true }, 'own clump (as in the spec)') : [],
      choices.map((c) => h('option', { value: c, selected: c === value }, `clump: ${c}`)));
    input.addEventListener('change', () => {
      if (input.value === '') setAt(spec, `${speciesPointer}/shape`, undefined);
      else if (input.value !== '__own__') setAt(spec, `${speciesPointer}/shape`, { clump: input.value });
      onChange('value');
    });
    const f = field({ label: 'Grain shape', input, hint: hintFor(`${speciesPointer}/shape`) });
    register(pointer, input, f.error);
    return f.wrap;
  }

  function group(pointer, legend, ...children) {
    const error = h('p', { class: 'field-error' });
    const el = h('fieldset', { dataset: { pointerGroup: pointer } }, h('legend', {}, legend), error, ...children);
    groups.set(pointer, { element: el, error });
    return el;
  }

  function arrayRows(pointer, itemLabel, makeRow, makeNew, minItems) {
    const items = Array.isArray(getAt(spec, pointer)) ? getAt(spec, pointer) : [];
    const rows = items.map((_, i) => {
      const remove = h('button', {
        type: 'button', class: 'secondary', disabled: items.length <= minItems,
        'aria-label': `Remove ${itemLabel.toLowerCase()} ${i + 1}`,
        onClick: () => { items.splice(i, 1); onChange('structure', `${pointer}/${Math.max(0, i - 1)}`); },
      }, 'Remove');
      const el = group(`${pointer}/${i}`, `${itemLabel} ${i + 1}`, h('div', { class: 'fields' }, makeRow(`${pointer}/${i}`), remove));
      el.classList.add('row-group');
      return el;
    });
    const add = h('button', {
      type: 'button', class: 'secondary',
      onClick: () => {
        if (!Array.isArray(getAt(spec, pointer))) setAt(spec, pointer, []);
        const list = getAt(spec, pointer);
        list.push(makeNew(list));
        onChange('structure', `${pointer}/${list.length - 1}`);
      },
    }, `Add ${itemLabel.toLowerCase()}`);
    return [rows, add];
  }

  const segments = arrayRows('/flume/segments', 'Segment',
    (p) => [numberField(`${p}/length_m`, 'Length (m)'), numberField(`${p}/angle_deg`, 'Angle (\u00b0)')],
    () => ({ length_m: 1.0, angle_deg: 0 }), 1);

  const species = arrayRows('/species', 'Species',
    (p) => [
      textField(`${p}/name`, 'Name'),
      numberField(`${p}/mass_kg`, 'Mass (kg)'),
      numberField(`${p}/density_kg_m3`, 'Density (kg/m\u00b3)'),
      numberField(`${p}/diameter_min_m`, 'Smallest diameter (m)'),
      numberField(`${p}/diameter_max_m`, 'Largest diameter (m)'),
      shapeField(p),
    ],
    (list) => ({ name: `species${list.length + 1}`, mass_kg: 1.0, density_kg_m3: 2650, distribution: 'uniform', diameter_min_m: 0.01, diameter_max_m: 0.02 }),
    1);

  const contactRows = KINDS.map(([kind, label]) => group(`/contact/${kind}`, label, h('div', { class: 'fields' },
    numberField(`/contact/${kind}/friction`, 'Friction \u03bc'),
    numberField(`/contact/${kind}/rolling_friction`, 'Rolling friction \u03bc_r'),
    numberField(`/contact/${kind}/restitution`, 'Restitution e'))));

  const element = h('div', { class: 'spec-form' },
    group('', 'Job',
      h('div', { class: 'fields' }, textField('/name', 'Name'), textField('/tags', 'Tags', { list: true }))),
    group('/flume', 'Flume',
      h('div', { class: 'fields' },
        numberField('/flume/width_m', 'Width (m)'),
        numberField('/flume/side_wall_height_m', 'Side wall height (m)')),
      group('/flume/segments', 'Segments, upstream to downstream (the last is the horizontal runout channel)', segments[0], segments[1]),
      group('/flume/tank', 'Release tank', h('div', { class: 'fields' },
        numberField('/flume/tank/length_m', 'Length (m)'),
        numberField('/flume/tank/wall_height_m', 'Wall height (m)'),
        selectField('/flume/tank/floor', 'Floor'))),
      group('/flume/base', 'Base', h('div', { class: 'fields' },
        selectField('/flume/base/kind', 'Kind'),
        numberField('/flume/base/diameter_m', 'Base sphere diameter (m)')))),
    group('/material', 'Material', h('div', { class: 'fields' },
      numberField('/material/youngs_modulus_pa', "Young's modulus (Pa)"),
      numberField('/material/poisson_ratio', "Poisson's ratio"))),
    group('/species', 'Species (grains)', species[0], species[1]),
    group('/contact', 'Contact', h('div', { class: 'fields' },
      selectField('/contact/preset', 'Model preset'),
      selectField('/contact/rolling_model', 'Rolling resistance model')), contactRows),
    group('/run', 'Run', h('div', { class: 'fields' },
      numberField('/run/end_time_s', 'End time (s)'),
      numberField('/run/settle_max_time_s', 'Longest settling time (s)'),
      numberField('/run/output_interval_s', 'Output interval (s)'),
      numberField('/run/seed', 'Seed', { integer: true }))),
    group('/observables', 'Observables', h('div', { class: 'fields' },
      numberField('/observables/deposit_bin_width_m', 'Deposit bin width (m)'),
      textField('/observables/stations_x_m', 'Stations x (m)', { list: true, numeric: true }))));

  return {
    element,
    control: (pointer) => controls.get(pointer),
    group: (pointer) => groups.get(pointer),
    controls,
    groups,
  };
}
