// Browser test of the viewer page: opens it from disk in headless Chromium and checks it against values
// computed independently in C++ (tests/browser/viewer_fixture.h, or any solution with the same
// expected-values file).
// Usage: node viewer_test.mjs PAGE.html EXPECTED.json
//   EXPECTED.json: {start, end, final: [{name, position}], samples: [{t, q, tool, blocks, current_move}]}
//   (tool: the world tool pose, 16 numbers row-major; current_move: index or null).
// Exit 0 when every check passes, 1 when one fails, 77 (skip) when Chromium or playwright-core is missing.
import fs from 'node:fs';
import { findChromium, launch, openViewer, SKIP } from './chromium.mjs';
import { decodePng, distinctColours } from './png.mjs';

const [html, expectedPath] = process.argv.slice(2);
if (!html || !expectedPath) {
  console.error('usage: node viewer_test.mjs PAGE.html EXPECTED.json');
  process.exit(2);
}
const found = await findChromium();
if (!found.chromium) {
  console.log(`SKIP: viewer browser test: ${found.reason}`);
  process.exit(SKIP);
}
const expected = JSON.parse(fs.readFileSync(expectedPath, 'utf8'));

let passed = 0;
let failed = 0;
function check(name, ok, detail = '') {
  if (ok) { passed += 1; console.log(`ok - ${name}`); } else { failed += 1; console.log(`not ok - ${name}${detail ? `: ${detail}` : ''}`); }
}
const maxDiff = (a, b) => (a.length !== b.length ? Infinity : Math.max(0, ...a.map((x, i) => Math.abs(x - b[i]))));
function blocksDiff(actual, wanted) {
  let worst = 0;
  for (const w of wanted) {
    const a = actual.find((b) => b.name === w.name);
    worst = Math.max(worst, a ? maxDiff(a.position, w.position) : Infinity);
  }
  return actual.length === wanted.length ? worst : Infinity;
}

const { browser, close } = await launch(found.chromium);
try {
  // One page load (a load costs seconds in software WebGL): opened at #t=end, which must seek on load.
  const { page, problems, requests } = await openViewer(browser, html, '#t=end');
  const onLoad = await page.evaluate(() => window.viewer.state());
  check('#t=end seeks to the end on load', Math.abs(onLoad.t - expected.end) < 1e-12 && blocksDiff(onLoad.blocks, expected.final) < 1e-6,
        `t = ${onLoad.t}`);
  const info = await page.evaluate(() => ({ start: window.viewer.start, end: window.viewer.end, revision: window.viewer.threeRevision }));
  check('the page starts and exposes window.viewer', info.end !== undefined, JSON.stringify(info));
  check('the trajectory spans the expected times', Math.abs(info.start - expected.start) < 1e-9 && Math.abs(info.end - expected.end) < 1e-9,
        `page [${info.start}, ${info.end}], expected [${expected.start}, ${expected.end}]`);

  const shot = decodePng(await page.locator('#view canvas').screenshot());
  const colours = distinctColours(shot);
  check('the canvas is drawn (many distinct colours)', colours >= 200, `${colours} distinct colours in ${shot.width}x${shot.height}`);

  for (const s of expected.samples) {
    const state = await page.evaluate((t) => window.viewer.seek(t), s.t);
    const t = Math.min(Math.max(s.t, expected.start), expected.end);
    check(`t=${s.t}: time`, Math.abs(state.t - t) < 1e-12, `${state.t}`);
    const dq = maxDiff(state.q, s.q);
    check(`t=${s.t}: joint values equal the trajectory's`, dq < 1e-9, `max |dq| = ${dq}`);
    const dtool = maxDiff(state.tool, s.tool);
    check(`t=${s.t}: the page's FK of the tool equals the C++ FK`, dtool < 1e-9, `max |d| = ${dtool}`);
    const dblocks = blocksDiff(state.blocks, s.blocks);
    check(`t=${s.t}: block positions (held ones follow the tool)`, dblocks < 1e-9, `max |d| = ${dblocks}`);
    check(`t=${s.t}: current move`, state.currentMove === s.current_move, `page ${state.currentMove}, expected ${s.current_move}`);
    const highlighted = await page.evaluate(() => [...document.querySelectorAll('#moves li')].map((li) => li.classList.contains('current')));
    const wantHighlighted = highlighted.map((_, i) => i === s.current_move);
    check(`t=${s.t}: the panel highlights the current move`, JSON.stringify(highlighted) === JSON.stringify(wantHighlighted));
  }

  if (expected.panel) {
    const panel = await page.evaluate(() => ({
      meta: document.getElementById('meta').textContent,
      moves: [...document.querySelectorAll('#moves li')].map((li) => (li.querySelector('.motions') || {}).textContent || ''),
    }));
    check('the header gives the motion against its lower bound', panel.meta.includes(expected.panel.meta), panel.meta);
    const wrong = expected.panel.moves.map((want, i) => [i, want, panel.moves[i]]).filter(([, want, got]) => want !== got);
    check('each move says its time against its bound, its clearance, arms and paths',
          panel.moves.length === expected.panel.moves.length && wrong.length === 0,
          wrong.map(([i, want, got]) => `move ${i + 1}: '${got}', expected '${want}'`).join(' | '));
  }

  const atEnd = await page.evaluate(() => window.viewer.seek(Infinity));
  const dfinal = blocksDiff(atEnd.blocks, expected.final);
  check('seeking to the end shows every block at its final position', dfinal < 1e-6, `max |d| = ${dfinal}`);
  check('at the end no block is held', atEnd.blocks.every((b) => !b.held));

  await page.evaluate((t) => { window.viewer.seek(t); window.viewer.play(); }, expected.start);
  await page.waitForFunction((t) => window.viewer.state().t > t, expected.start, { timeout: 10000 })
    .then(() => check('play advances the time', true), (e) => check('play advances the time', false, e.message));
  const paused = await page.evaluate(() => { window.viewer.pause(); return window.viewer.state().t; });
  await page.waitForTimeout(200);
  check('pause stops the time', (await page.evaluate(() => window.viewer.state().t)) === paused);

  const mid = expected.samples[Math.floor(expected.samples.length / 2)];
  const numberState = await page.evaluate((t) => new Promise((resolve) => {
    window.addEventListener('hashchange', () => resolve(window.viewer.state()), { once: true });
    window.location.hash = `t=${t}`;
  }), mid.t);
  check(`#t=${mid.t} (a hash change) seeks`, maxDiff(numberState.q, mid.q) < 1e-9, `t = ${numberState.t}`);

  check('no script errors', problems.length === 0, problems.join(' | '));
  const external = requests.filter((u) => !/^(file|blob|data):/.test(u));
  check('no network requests', external.length === 0, external.join(' '));
  await page.close();
} catch (error) {
  check('the test ran to its end', false, error.stack || String(error));
} finally {
  await close();
}
console.log(`viewer browser test: ${passed} passed, ${failed} failed`);
process.exit(failed === 0 ? 0 : 1);
