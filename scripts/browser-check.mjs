// Renders HTML reports in headless Chromium (playwright-core, the system's /usr/bin/chromium,
// no network) at 800 px and 1200 px wide and fails on: console errors or page errors, any
// request that is not a file: or data: URL, images that do not load, horizontal overflow at
// 800 px, a figure's legend over one of its plotting areas, overlapping or clipped text in a
// figure, and an animation that does not move. Saves full-page screenshots.
//   node scripts/browser-check.mjs OUT_DIR NAME=path/report.html ...
import { chromium } from 'playwright-core';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';

const [outDir, ...pages] = process.argv.slice(2);
const flags = ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
  '--disable-background-networking', '--disable-component-update', '--disable-sync'];
let failures = 0;
const fail = (page, what) => { failures++; console.log(`FAIL ${page}: ${what}`); };

for (const spec of pages) {
  const [name, file] = spec.split('=');
  const profile = fs.mkdtempSync(path.join(os.tmpdir(), 'rotormodal-chromium-'));
  const ctx = await chromium.launchPersistentContext(profile, {
    executablePath: process.env.CHROMIUM || '/usr/bin/chromium', headless: true, args: flags,
    viewport: { width: 800, height: 1000 },
  });
  const page = await ctx.newPage();
  const errors = [];
  page.on('console', m => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', e => errors.push(String(e)));
  page.on('request', r => { if (!/^(file|data|about):/.test(r.url())) errors.push('network request ' + r.url()); });
  page.on('requestfailed', r => errors.push('failed request ' + r.url()));
  await page.goto('file://' + path.resolve(file), { waitUntil: 'load' });
  await page.waitForTimeout(400);
  for (const e of errors) fail(name, 'console: ' + e);
  const r = await page.evaluate(() => {
    const out = { images: [], overflow: 0, legend: [], overlap: [], clipped: [], figures: 0, moves: null };
    for (const im of document.images) if (!im.complete || im.naturalWidth === 0) out.images.push(im.src);
    out.overflow = document.documentElement.scrollWidth - window.innerWidth;
    const meet = (a, b, tol) => Math.min(a.right, b.right) - Math.max(a.left, b.left) > tol && Math.min(a.bottom, b.bottom) - Math.max(a.top, b.top) > tol;
    for (const fig of document.querySelectorAll('figure')) {
      const svg = fig.querySelector('svg'); if (!svg) continue; out.figures++;
      const id = fig.id, box = svg.getBoundingClientRect();
      const legend = svg.querySelector('g.legend');
      const areas = [...svg.querySelectorAll('rect.plot-area')].map(a => a.getBoundingClientRect());
      if (legend) for (const a of areas) if (meet(legend.getBoundingClientRect(), a, 0.5)) out.legend.push(id);
      const texts = [...svg.querySelectorAll('text')].filter(t => t.textContent.trim() !== '').map(t => ({ s: t.textContent.trim(), b: t.getBoundingClientRect() }));
      for (const t of texts) if (t.b.left < box.left - 1 || t.b.right > box.right + 1 || t.b.top < box.top - 1 || t.b.bottom > box.bottom + 1) out.clipped.push(`${id}: "${t.s}"`);
      for (let i = 0; i < texts.length; i++) for (let j = i + 1; j < texts.length; j++)
        if (meet(texts[i].b, texts[j].b, 1.0)) out.overlap.push(`${id}: "${texts[i].s}" / "${texts[j].s}"`);
    }
    const anim = document.querySelector('#shape-animation polyline');
    if (anim) { out.moves = anim.getAttribute('points'); }
    return out;
  });
  for (const i of r.images) fail(name, 'image not loaded: ' + i);
  if (r.overflow > 0) fail(name, `horizontal overflow at 800 px: ${r.overflow} px`);
  for (const l of r.legend) fail(name, `legend over the data in figure ${l}`);
  for (const o of r.overlap) fail(name, 'overlapping text: ' + o);
  for (const c of r.clipped) fail(name, 'clipped text: ' + c);
  if (r.moves !== null) {
    await page.waitForTimeout(300);
    const later = await page.evaluate(() => document.querySelector('#shape-animation polyline').getAttribute('points'));
    if (later === r.moves) fail(name, 'the mode-shape animation does not move');
    const n = await page.evaluate(() => document.querySelectorAll('#shape-animation option').length);
    if (n < 2) fail(name, `the animation offers ${n} modes`);
    await page.click('#shape-animation button');
    const paused = await page.evaluate(() => document.querySelector('#shape-animation button').textContent);
    if (paused !== 'Play') fail(name, 'play/pause does not pause');
  }
  console.log(`${name}: ${r.figures} figures, overflow ${r.overflow} px, ${errors.length} console errors`);
  fs.mkdirSync(outDir, { recursive: true });
  await page.screenshot({ path: path.join(process.env.SHOTS_800 || outDir, `report-${name}-800px.png`), fullPage: true });
  await page.setViewportSize({ width: 1200, height: 1000 });
  await page.waitForTimeout(200);
  await page.screenshot({ path: path.join(outDir, `report-${name}.png`), fullPage: true });
  await ctx.close();
  fs.rmSync(profile, { recursive: true, force: true });
}
if (failures) { console.log(`${failures} failure(s)`); process.exit(1); }
console.log('browser check passed');
