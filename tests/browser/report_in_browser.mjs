// Opens a generated bound report in Debian's Chromium, as a new user would:
//   node report_in_browser.mjs REPORT_DIR [MAX_BYTES]
// Fails (exit 1, one line per fault) on a console error or page error, any request other than the
// page itself, a figure without a bounding box, a figure count that differs from report.json, a
// table-of-contents link that does not bring its section to the top, or an index.html above
// MAX_BYTES (default 3 MB). Writes REPORT_DIR/screenshot.png (the whole page) and
// REPORT_DIR/screenshot_top.png (the first screens: overview and first figures).
import { chromium } from 'playwright-core';
import fs from 'node:fs';
import path from 'node:path';
import { pathToFileURL } from 'node:url';

const [dir, maxArg] = process.argv.slice(2);
if (!dir) {
  console.error('usage: node report_in_browser.mjs REPORT_DIR [MAX_BYTES]');
  process.exit(2);
}
const maxBytes = maxArg ? Number(maxArg) : 3e6;
const index = path.resolve(dir, 'index.html');
const faults = [];
const size = fs.statSync(index).size;
if (size > maxBytes) faults.push(`index.html is ${size} bytes, above ${maxBytes}`);
const report = JSON.parse(fs.readFileSync(path.resolve(dir, 'report.json'), 'utf8'));
const expectedFigures = report.scenarios.reduce((n, s) => n + Object.keys(s.figures || {}).length, 0);

const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
  headless: true,
  // Root needs --no-sandbox; the rest keep Chromium off this closed network.
  args: ['--no-sandbox', '--disable-gpu', '--disable-background-networking', '--disable-component-update',
         '--disable-sync', '--no-first-run', '--disable-quic'],
});
try {
  const page = await browser.newPage({ viewport: { width: 1280, height: 900 } });
  const url = pathToFileURL(index).href;
  page.on('console', (m) => { if (m.type() === 'error') faults.push(`console error: ${m.text()}`); });
  page.on('pageerror', (e) => faults.push(`page error: ${e.message}`));
  page.on('request', (r) => {
    if (r.url() !== url && !r.url().startsWith('data:')) faults.push(`request other than the page: ${r.url()}`);
  });
  await page.goto(url, { waitUntil: 'load' });

  const figures = await page.$$eval('.fig svg', (svgs) => svgs.map((s) => {
    const b = s.getBoundingClientRect();
    return { w: b.width, h: b.height, title: (s.querySelector('title') || {}).textContent || '' };
  }));
  if (figures.length !== expectedFigures)
    faults.push(`${figures.length} figures on the page, report.json has ${expectedFigures}`);
  figures.forEach((f, i) => { if (!(f.w > 0 && f.h > 0)) faults.push(`figure ${i} (${f.title}) has an empty box`); });

  const anchors = await page.$$eval('a[href^="#"]', (as) => [...new Set(as.map((a) => a.getAttribute('href')))]);
  if (anchors.length === 0) faults.push('no table-of-contents link');
  for (const href of anchors) {
    const id = href.slice(1);
    await page.evaluate(() => window.scrollTo(0, 0));
    const link = page.locator(`ul a[href="${href}"]`).first();
    if (await link.count() === 0) { faults.push(`${href}: not in the contents list`); continue; }
    await link.click();
    const landed = await page.evaluate((target) => {
      const el = document.getElementById(target);
      if (!el) return 'missing';
      const top = el.getBoundingClientRect().top;
      const atBottom = window.scrollY + window.innerHeight >= document.documentElement.scrollHeight - 2;
      return Math.abs(top) <= 2 || (atBottom && top >= 0) ? 'ok' : `top at ${top.toFixed(0)} px`;
    }, id);
    if (landed !== 'ok') faults.push(`${href}: section ${landed}`);
  }

  await page.evaluate(() => window.scrollTo(0, 0));
  await page.screenshot({ path: path.resolve(dir, 'screenshot_top.png'), clip: { x: 0, y: 0, width: 1280, height: 2400 }, fullPage: true });
  await page.screenshot({ path: path.resolve(dir, 'screenshot.png'), fullPage: true });
  console.log(`report_in_browser: ${figures.length} figures, ${anchors.length} contents links, index.html ${size} bytes, ` +
              `screenshots in ${dir}`);
} finally {
  await browser.close();
}
for (const f of faults) console.error(f);
process.exit(faults.length ? 1 : 0);
