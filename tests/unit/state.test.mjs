// The permalink state module (www/state.js) on its own, in Node with no browser (`make
// test-unit`): reading a query string, writing one, and listing what was ignored with why.
// The widget is a stand-in that validates like the real one (which the browser tests use): it
// throws an Error with a message on a bad value.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { parseQuery, toQuery, linkTo, restoreValues, describeIgnored, widgetState } from '../../www/state.js';

/**
 * A stand-in for the page description (Rust's page_description(), whose real form the browser
 * tests read): the chapters with the settings chapter 2's stand-in widget takes, the preset
 * setting, and the limit on a link's values.
 */
const chapter = (id, title, settings = []) => ({ id, title, settings });
const PAGE = {
  chapters: [chapter('intro', 'Introduction'), chapter('1', '1 Relativistic momentum'),
    chapter('2', '2 Delayed force', ['a', 'dt', 'method', 'preset', 'speed']), chapter('3', '3 Both together'),
    chapter('closing', 'Closing')],
  settings: [{ name: 'preset', input: 'preset-buttons' }, { name: 'a', input: 'number' }],
  themes: ['light', 'dark', 'projector'],
  units: ['natural', 'si'],
  maxValueChars: 64,
  controlSets: [{ name: 'full' }, { name: 'basic', keeps: ['play', 'reset', 'a', 'preset'] }],
};
const CH2 = PAGE.chapters[2];

/** A stand-in widget for chapter 2: fields a, dt, method; a must be a number, dt in (0, 0.1]. */
function fakeWidget() {
  const values = { a: '0.01', dt: '0.005', method: 'accurate', preset: '', speed: '2' };
  const applied = [];
  let xy = "";
  return {
    applied,
    fields: () => 'a dt method',
    set_param(name, value) {
      const x = Number(value);
      if ((name === 'a' || name === 'speed') && !(value.trim() !== '' && Number.isFinite(x))) {
        throw new Error(`Amplitude ${name} must be a number; “${value}” is not a number.`);
      }
      if (name === 'dt' && !(x > 0 && x <= 0.1)) throw new Error(`Time step dτ must be a number from 0.00001 to 0.1, not ${value}.`);
      if (name === 'preset' && value !== 'fig2.2') throw new Error(`preset = ${JSON.stringify(value)}: must be one of fig2.2`);
      values[name] = value;
      applied.push(name);
    },
    plots_value: () => '',
    xy_value: () => xy,
    set_xy: (text) => { xy = text; },
    state_pairs: () => Object.entries(values).filter(([n, v]) => v !== '' && !(n === 'speed' && v === '2')),
  };
}

test('a query string is read into chapter, embed flag and values', () => {
  const s = parseQuery('?chapter=2&a=0.05&dt=0.005&method=thesis&embed=1', PAGE);
  assert.deepEqual(s, {
    chapter: '2', embed: true, theme: null, units: null, view: { plots: '', controls: 'full', xy: '' }, values: { a: '0.05', dt: '0.005', method: 'thesis' }, ignored: [], unknownChapter: null,
  });
  assert.deepEqual(parseQuery('', PAGE), { chapter: 'intro', embed: false, theme: null, units: null, view: { plots: '', controls: 'full', xy: '' }, values: {}, ignored: [], unknownChapter: null });
});

test('a link may ask for a theme; an unknown one is ignored with a reason and round-trips out', () => {
  assert.equal(parseQuery('?chapter=2&theme=projector', PAGE).theme, 'projector');
  const s = parseQuery('?theme=sepia&a=1', PAGE);
  assert.equal(s.theme, null);
  assert.deepEqual(s.values, { a: '1' }, 'the theme is the page\'s, not a widget setting');
  assert.deepEqual(s.ignored.map((i) => [i.name, i.value]), [['theme', 'sepia']]);
  assert.match(s.ignored[0].reason, /must be one of light, dark, projector/);
  assert.equal(toQuery({ chapter: '1', embed: false, theme: 'dark', values: { a: '2' } }), '?chapter=1&a=2&theme=dark');
  assert.equal(widgetState('2', fakeWidget(), false, 'dark').theme, 'dark');
});

test('a link may ask for SI units with a mass and a spring constant, in any order', () => {
  const si = { system: 'si', mass: '2', k: '0.5' };
  assert.deepEqual(parseQuery('?chapter=1&units=si&mass=2&k=0.5', PAGE).units, si);
  assert.deepEqual(parseQuery('?k=0.5&mass=2&units=si', PAGE).units, si, 'order does not matter');
  assert.deepEqual(parseQuery('?units=si', PAGE).units, { system: 'si', mass: '', k: '' });
  const s = parseQuery('?units=imperial&mass=2&a=1', PAGE);
  assert.deepEqual(s.units, { system: 'natural', mass: '2', k: '' });
  assert.deepEqual(s.values, { a: '1' }, 'units, mass and k are the page\'s, not widget settings');
  assert.deepEqual(s.ignored.map((i) => [i.name, i.value]), [['units', 'imperial']]);
  assert.match(s.ignored[0].reason, /must be one of natural, si; showing nondimensional values/);
  const state = { chapter: '1', embed: false, theme: null, values: { a: '2' } };
  assert.equal(toQuery({ ...state, units: si }), '?chapter=1&a=2&units=si&mass=2&k=0.5');
  assert.equal(toQuery({ ...state, units: { system: 'si', mass: '', k: '' } }), '?chapter=1&a=2&units=si');
  assert.equal(toQuery({ ...state, units: { system: 'natural', mass: '2', k: '' } }), '?chapter=1&a=2');
  assert.deepEqual(parseQuery(toQuery({ ...state, units: si }), PAGE).units, si, 'round trip');
});

test('an unknown chapter, a bad embed flag, a repeated or overlong value are ignored with a reason', () => {
  const long = '9'.repeat(65);
  const s = parseQuery(`?chapter=7&embed=yes&a=1&a=2&dt=${long}`, PAGE);
  assert.equal(s.chapter, 'intro');
  assert.equal(s.unknownChapter, '7');
  assert.equal(s.embed, false);
  assert.deepEqual(s.values, { a: '1' });
  assert.deepEqual(s.ignored.map((i) => [i.name, i.value]), [['chapter', '7'], ['embed', 'yes'], ['a', '2'], ['dt', long]]);
  assert.match(s.ignored[0].reason, /must be one of intro, 1, 2, 3, closing/);
  assert.match(s.ignored[2].reason, /more than once/);
  assert.match(s.ignored[3].reason, /longer than 64 characters/);
});

test('writing and reading a state round-trips, and the link is absolute without a fragment', () => {
  const state = { chapter: '3', embed: false, values: { a: '0.5', stiffness: 'rest-frame', x2: '-0.25' } };
  const back = parseQuery(toQuery(state), PAGE);
  assert.deepEqual({ chapter: back.chapter, embed: back.embed, values: back.values }, state);
  assert.equal(toQuery({ ...state, embed: true }), '?chapter=3&a=0.5&stiffness=rest-frame&x2=-0.25&embed=1');
  assert.equal(linkTo(state, 'https://example.org/course/springs/?chapter=1#top'),
    'https://example.org/course/springs/?chapter=3&a=0.5&stiffness=rest-frame&x2=-0.25');
});

test('restoring values applies the preset first, and reports refused and unknown settings', () => {
  const widget = fakeWidget();
  const ignored = restoreValues(widget, { a: '0.02', dt: '0', colour: 'red', preset: 'fig2.2', method: 'thesis' }, CH2, PAGE);
  assert.deepEqual(widget.applied, ['preset', 'a', 'method']);
  assert.deepEqual(ignored.map((i) => [i.name, i.control]), [['dt', true], ['colour', false]]);
  assert.equal(describeIgnored(ignored[0]), 'Time step dτ must be a number from 0.00001 to 0.1, not 0.', 'the widget\'s sentence as it is');
  assert.equal(describeIgnored(ignored[1]), 'colour = "red": not a setting of this chapter (it has a, dt, method, preset, speed)');
  assert.deepEqual(widgetState('2', widget).values, { a: '0.02', dt: '0.005', method: 'thesis', preset: 'fig2.2' });
});

test('a markup payload stays a plain string in the ignored list', () => {
  const payload = '<img src=x onerror=alert(1)>';
  const s = parseQuery(`?chapter=2&${new URLSearchParams({ a: payload })}`, PAGE);
  const ignored = restoreValues(fakeWidget(), s.values, CH2, PAGE);
  assert.equal(ignored.length, 1);
  assert.equal(describeIgnored(ignored[0]), `Amplitude a must be a number; “${payload}” is not a number.`);
});

test('the embed snippet escapes the link and title, and can leave out the resizer script', async () => {
  const { embedSnippet } = await import('../../www/embed.js');
  const url = 'https://example.org/course/springs/?chapter=2&a=0.05&embed=1';
  const snippet = embedSnippet(url, 812.4, 'Springs: "2" <delayed>');
  assert.equal(snippet, '<iframe src="https://example.org/course/springs/?chapter=2&amp;a=0.05&amp;embed=1" '
    + 'title="Springs: &quot;2&quot; &lt;delayed>" loading="lazy"\n  style="width: 100%; height: 812px; border: 0;"></iframe>\n'
    + '<script src="https://example.org/course/springs/www/embed-host.js" defer></script>');
  assert.doesNotMatch(embedSnippet(url, 500, 't', false), /<script/);
});

test('a value the control could not show (not among the options of a menu) is refused', () => {
  const widget = fakeWidget();
  const offered = (name) => (name === 'method' ? ['accurate', 'thesis'] : null);
  const ignored = restoreValues(widget, { method: 'rk4', a: '0.3' }, CH2, PAGE, offered);
  assert.deepEqual(widget.applied, ['a']);
  assert.equal(describeIgnored(ignored[0]), 'method = "rk4": the page offers accurate, thesis');
});

test('a value refused before the one it needs is tried again after it (beads before their step)', () => {
  // A stand-in chapter 4 widget: N above 256 needs dt at most 0.0005.
  const applied = [];
  let dt = 0.001;
  const widget = {
    set_param(name, value) {
      if (name === 'N' && Number(value) > 256 && dt > 0.0005) throw new Error('Beads N: with this value the chain cannot take the time step dτ.');
      if (name === 'dt') dt = Number(value);
      applied.push([name, value]);
    },
  };
  const CH4 = { id: '4', settings: ['N', 'dt', 'L'] };
  const ignored = restoreValues(widget, { N: '1024', dt: '0.0004' }, CH4, PAGE);
  assert.deepEqual(ignored, [], 'both taken');
  assert.deepEqual(applied, [['dt', '0.0004'], ['N', '1024']]);
  dt = 0.001;
  const still = restoreValues(widget, { N: '1024', dt: '0.002', L: '1' }, CH4, PAGE);
  assert.deepEqual(still.map((i) => [i.name, i.sentence]), [['N', true]], 'refused twice: reported once, in the link\'s order');
});

test('a compact embed link keeps its plots and control set, and an unknown control set is ignored', () => {
  const s = parseQuery('?chapter=2&embed=1&plots=position,energy&controls=basic&a=0.05', PAGE);
  assert.deepEqual(s.view, { plots: 'position,energy', controls: 'basic', xy: '' });
  assert.deepEqual(s.values, { a: '0.05' }, 'plots and controls are not widget settings');
  const back = toQuery({ chapter: '2', embed: true, values: { a: '0.05' }, view: s.view });
  assert.equal(back, '?chapter=2&a=0.05&plots=position%2Cenergy&controls=basic&embed=1');
  assert.deepEqual(parseQuery(back, PAGE).view, s.view, 'round trip');
  assert.equal(toQuery({ chapter: '2', values: {}, view: { plots: '', controls: 'full' } }), '?chapter=2', 'the full widget adds nothing');
  const bad = parseQuery('?controls=tiny', PAGE);
  assert.equal(bad.view.controls, 'full');
  assert.equal(describeIgnored(bad.ignored[0]), 'controls = "tiny": must be one of full, basic; showing every control');
  assert.deepEqual(widgetState('2', fakeWidget(), true, null, null, 'basic').view, { plots: '', controls: 'basic', xy: '' });
});

test('a link keeps the graph\'s axes as xy=across,up and writes them back from the widget', () => {
  const s = parseQuery('?chapter=2&xy=x1,p1&a=0.05', PAGE);
  assert.equal(s.view.xy, 'x1,p1');
  assert.deepEqual(s.values, { a: '0.05' }, 'xy is not a widget setting: the widget checks its names');
  const back = toQuery({ chapter: '2', values: {}, view: { plots: '', controls: 'full', xy: 'x1,p1' } });
  assert.equal(back, '?chapter=2&xy=x1%2Cp1');
  assert.equal(parseQuery(back, PAGE).view.xy, 'x1,p1', 'round trip');
  const widget = fakeWidget();
  widget.set_xy('tau,delay1');
  assert.equal(widgetState('2', widget).view.xy, 'tau,delay1');
  assert.equal(toQuery({ chapter: '2', values: {}, view: { plots: '', controls: 'full', xy: '' } }), '?chapter=2', 'the chapter\'s own axes add nothing');
});
