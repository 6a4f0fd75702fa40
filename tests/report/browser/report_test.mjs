// Opens report pages in Debian's headless Chromium (puppeteer-core, never a downloaded browser)
// and checks them as a reader would see them:
//   every image loaded, every video playable (readyState 4, ffprobe's duration and size, seeks, plays),
//   no console error, page error, failed request or request leaving file://,
//   the counts on the page equal the summary.json files', a failed run shown as failed,
//   every in-page link (errata included) and every file link resolves, no sideways scrolling on a
//   phone, click-to-enlarge opens the picture.
// Saves a full-page screenshot of the first page, its videos paused a second into playing (and a
// phone-sized one beside it).
//
//   node report_test.mjs [--screenshot PNG] [--profile DIR] [--expect-failed RUN]... PAGE.html...
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));
const CHROMIUM = '/usr/bin/chromium';

function parseArgs(argv) {
  const a = { screenshot: null, profile: null, expectFailed: [], pages: [] };
  for (let i = 0; i < argv.length; ++i) {
    if (argv[i] === '--screenshot') a.screenshot = argv[++i];
    else if (argv[i] === '--profile') a.profile = argv[++i];
    else if (argv[i] === '--expect-failed') a.expectFailed.push(argv[++i]);
    else if (argv[i].startsWith('--')) throw new Error(`unknown option ${argv[i]}`);
    else a.pages.push(path.resolve(argv[i]));
  }
  if (a.pages.length === 0) throw new Error('usage: node report_test.mjs [--screenshot PNG] [--profile DIR] [--expect-failed RUN]... PAGE.html...');
  return a;
}

async function loadPuppeteer() {
  try {
    return (await import('puppeteer-core')).default;
  } catch (e) {
    throw new Error(`puppeteer-core is not installed in ${here}/node_modules: run \`npm ci\` there ` +
                    `(bash scripts/install-deps.sh does) (${e.message})`);
  }
}

const failures = [];
function check(ok, what) {
  if (!ok) failures.push(what);
  return ok;
}

function ffprobe(file) {
  const out = execFileSync('ffprobe', ['-v', 'error', '-select_streams', 'v:0',
    '-show_entries', 'stream=width,height,r_frame_rate:format=duration', '-of', 'json', file]);
  const j = JSON.parse(out.toString());
  const [num, den] = j.streams[0].r_frame_rate.split('/').map(Number);
  return { width: j.streams[0].width, height: j.streams[0].height, duration: Number(j.format.duration), fps: num / den };
}

function readSummary(file) {
  return JSON.parse(fs.readFileSync(file, 'utf8'));
}

async function checkPage(browser, file, args, index) {
  const tag = path.relative(process.cwd(), file);
  check(fs.existsSync(file), `${tag}: the page does not exist`);
  const page = await browser.newPage();
  const problems = [];
  page.on('console', (m) => { if (m.type() === 'error') problems.push(`console error: ${m.text()}`); });
  page.on('pageerror', (e) => problems.push(`page error: ${e.message}`));
  page.on('requestfailed', (r) => {
    // A media element cancels its own range requests when it reloads or seeks: not a failure.
    if (r.resourceType() === 'media' && r.failure()?.errorText === 'net::ERR_ABORTED') return;
    problems.push(`request failed: ${r.url()} (${r.failure()?.errorText})`);
  });
  page.on('request', (r) => {
    if (!/^(file|data|about|blob):/.test(r.url())) problems.push(`request leaving file://: ${r.url()}`);
  });
  await page.setViewport({ width: 1280, height: 900 });
  await page.goto(pathToFileURL(file).href, { waitUntil: 'load', timeout: 30000 });

  // Images: loaded and decoded.
  const images = await page.$$eval('img', (imgs) => imgs.map((i) => ({ src: i.getAttribute('src'), w: i.naturalWidth, done: i.complete })));
  check(images.length > 0, `${tag}: no image on the page`);
  for (const i of images) check(i.done && i.w > 0, `${tag}: image ${i.src} did not load (naturalWidth ${i.w})`);
  const posters = await page.$$eval('video[poster]', (vs) => Promise.all(vs.map((v) => new Promise((res) => {
    const im = new Image();
    im.onload = () => res({ src: v.getAttribute('poster'), w: im.naturalWidth });
    im.onerror = () => res({ src: v.getAttribute('poster'), w: 0 });
    im.src = v.poster;
  }))));
  for (const p of posters) check(p.w > 0, `${tag}: poster ${p.src} did not load`);

  // Videos: fully loaded, the file's duration and size, seekable.
  const sources = await page.$$eval('video', (vs) => vs.map((v) => v.getAttribute('src')));
  for (let k = 0; k < sources.length; ++k) {
    const src = sources[k];
    const state = await page.evaluate((k) => new Promise((res) => {
      const v = document.querySelectorAll('video')[k];
      const done = () => res({ ready: v.readyState, duration: v.duration, w: v.videoWidth, h: v.videoHeight,
                               error: v.error ? v.error.message || String(v.error.code) : null });
      v.addEventListener('canplaythrough', done, { once: true });
      v.addEventListener('error', done, { once: true });
      setTimeout(done, 20000);
      v.preload = 'auto';
      v.load();
    }), k);
    if (!check(state.ready === 4, `${tag}: video ${src} reached readyState ${state.ready}, not 4 (${state.error ?? 'no error'})`)) continue;
    const probe = ffprobe(fileURLToPath(new URL(src, pathToFileURL(file))));
    check(Math.abs(state.duration - probe.duration) <= 1 / probe.fps + 1e-3,
          `${tag}: video ${src} lasts ${state.duration} s in the browser, ${probe.duration} s by ffprobe`);
    check(state.w === probe.width && state.h === probe.height,
          `${tag}: video ${src} is ${state.w}x${state.h} in the browser, ${probe.width}x${probe.height} by ffprobe`);
    const seek = await page.evaluate((k) => new Promise((res) => {
      const v = document.querySelectorAll('video')[k];
      const target = v.duration / 2;
      const done = (ok) => res({ ok, target, at: v.currentTime, ready: v.readyState });
      v.addEventListener('seeked', () => done(true), { once: true });
      setTimeout(() => done(false), 10000);
      v.currentTime = target;
    }), k);
    check(seek.ok && Math.abs(seek.at - seek.target) <= 1 / probe.fps + 1e-3 && seek.ready >= 2,
          `${tag}: video ${src} did not seek to ${seek.target} s (at ${seek.at} s, readyState ${seek.ready})`);
  }

  // Playing: every video, muted, from the start for a second; the time must advance. The
  // screenshot is taken then, so each card shows a frame of its playing video (not the poster):
  // the viewport is the whole page meanwhile, since Chromium paints no frame of a video off screen.
  const fullHeight = await page.evaluate(() => document.documentElement.scrollHeight);
  if (index === 0 && args.screenshot) await page.setViewport({ width: 1280, height: fullHeight });
  const played = await page.evaluate(() => Promise.all([...document.querySelectorAll('video')].map(async (v) => {
    v.muted = true;
    v.currentTime = 0;
    try {
      await v.play();
    } catch (e) {
      return { src: v.getAttribute('src'), error: e.message, at: v.currentTime };
    }
    await new Promise((r) => setTimeout(r, 1000));
    v.pause();
    // The paused frame must have been presented (composited) before the screenshot.
    await new Promise((r) => { v.requestVideoFrameCallback(() => r()); v.currentTime = v.currentTime; setTimeout(r, 2000); });
    return { src: v.getAttribute('src'), error: null, at: v.currentTime };
  })));
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(() => setTimeout(r, 300)))));
  for (const p of played) {
    check(!p.error && p.at > 0.2, `${tag}: video ${p.src} did not play (at ${p.at} s after 1 s${p.error ? ': ' + p.error : ''})`);
  }
  if (index === 0 && args.screenshot) {
    await page.screenshot({ path: args.screenshot });
    await page.setViewport({ width: 1280, height: 900 });
  }

  // Counts: the summary table, the cards and the totals against the summary.json files they link.
  const runs = await page.$$eval('tr.run-row', (rows) => rows.map((r) => ({ ...r.dataset,
    failedCell: r.querySelector('td.fail')?.className ?? '', badge: r.querySelector('.badge')?.textContent ?? '' })));
  const cards = await page.$$eval('article.card', (cs) => cs.map((c) => ({ ...c.dataset,
    summary: c.querySelector('a[href$="summary.json"]')?.getAttribute('href'),
    pass: c.querySelectorAll('tr[data-result="pass"]').length,
    fail: c.querySelectorAll('tr[data-result="fail"]').length,
    skip: c.querySelectorAll('tr[data-result="skip"]').length,
    failVisible: [...c.querySelectorAll('tr.check-fail')].filter((t) => t.offsetHeight > 0).length })));
  check(runs.length > 0 && runs.length === cards.length, `${tag}: ${runs.length} rows against ${cards.length} cards`);
  const totals = { passed: 0, failed: 0, skipped: 0 };
  for (const c of cards) {
    const row = runs.find((r) => r.run === c.run);
    if (!check(row && c.summary, `${tag}: card ${c.run} without its row or its summary.json link`)) continue;
    const s = readSummary(fileURLToPath(new URL(c.summary, pathToFileURL(file))));
    for (const k of ['passed', 'failed', 'skipped']) {
      totals[k] += s.counts[k];
      check(Number(row[k]) === s.counts[k], `${tag}: ${c.run}: the table says ${k} = ${row[k]}, summary.json ${s.counts[k]}`);
      check(Number(c[k]) === s.counts[k], `${tag}: ${c.run}: the card says ${k} = ${c[k]}, summary.json ${s.counts[k]}`);
    }
    check(c.pass === s.counts.passed && c.fail === s.counts.failed && c.skip === s.counts.skipped,
          `${tag}: ${c.run}: the checks table has ${c.pass}/${c.fail}/${c.skip} rows, summary.json ${JSON.stringify(s.counts)}`);
    check(row.status === s.status && c.status === s.status, `${tag}: ${c.run}: status ${row.status} on the page, ${s.status} in summary.json`);
    if (s.counts.failed > 0) {
      check(/fail/.test(row.badge) && !/zero/.test(row.failedCell) && c.failVisible === s.counts.failed,
            `${tag}: ${c.run} has failed checks but does not show them (badge '${row.badge}', ${c.failVisible} visible)`);
    }
    if (args.expectFailed.includes(c.run)) {
      check(s.counts.failed > 0 && s.status === 'checks_failed', `${tag}: ${c.run} was expected to fail a check`);
      args.seenFailed.add(c.run);
    }
  }
  const shown = await page.$eval('.totals', (t) => ({ ...t.dataset }));
  for (const k of ['passed', 'failed', 'skipped']) {
    const key = 'total' + k[0].toUpperCase() + k.slice(1);
    check(Number(shown[key]) === totals[k], `${tag}: the header says ${shown[key]} ${k}, the summaries ${totals[k]}`);
  }

  // Links: in-page anchors (the errata's included) and files beside the page.
  const links = await page.$$eval('a[href]', (as) => as.map((a) => a.getAttribute('href')));
  const erratumLinks = links.filter((h) => h.startsWith('#erratum-'));
  check(erratumLinks.length > 0, `${tag}: no erratum link`);
  for (const h of new Set(links)) {
    if (h.startsWith('#')) {
      const found = await page.evaluate((id) => document.getElementById(id) !== null, decodeURIComponent(h.slice(1)));
      check(found, `${tag}: link ${h} has no target on the page`);
    } else {
      const url = new URL(h, pathToFileURL(file));
      if (check(url.protocol === 'file:', `${tag}: link ${h} leaves the folder`)) {
        check(fs.existsSync(fileURLToPath(url)), `${tag}: link ${h} points at a missing file`);
      }
    }
  }

  // Click to enlarge: the dialog shows the picture.
  if (await page.$('a.zoom')) {
    await page.click('a.zoom');
    const zoom = await page.waitForFunction(() => {
      const d = document.getElementById('zoom');
      const i = d && d.querySelector('img');
      return d.open && i && i.complete && i.naturalWidth > 0;
    }, { timeout: 5000 }).then(() => true, () => false);
    check(zoom, `${tag}: clicking a picture did not show it enlarged`);
    await page.keyboard.press('Escape');
  }

  // A phone: no sideways scrolling of the page (wide tables scroll inside their own box).
  await page.setViewport({ width: 390, height: 844, deviceScaleFactor: 1, isMobile: true, hasTouch: true });
  const overflow = await page.evaluate(() => document.documentElement.scrollWidth - window.innerWidth);
  check(overflow <= 1, `${tag}: on a 390 px wide phone the page scrolls sideways by ${overflow} px`);
  if (index === 0 && args.screenshot) {
    await page.screenshot({ path: args.screenshot.replace(/\.png$/, '') + '_phone.png', fullPage: true });
  }
  for (const p of problems) check(false, `${tag}: ${p}`);
  await page.close();
  return { images: images.length, videos: sources.length, runs: runs.length, errata: erratumLinks.length };
}

async function main() {
  const args = parseArgs(process.argv.slice(2));
  args.seenFailed = new Set();
  if (!fs.existsSync(CHROMIUM)) throw new Error(`${CHROMIUM} not found: install Debian's chromium (bash scripts/install-deps.sh)`);
  process.env.PUPPETEER_SKIP_DOWNLOAD = '1';
  const puppeteer = await loadPuppeteer();
  const profile = args.profile ?? fs.mkdtempSync(path.join(process.env.TMPDIR ?? '/tmp', 'robosim-report-'));
  fs.rmSync(profile, { recursive: true, force: true });
  fs.mkdirSync(profile, { recursive: true });
  const browser = await puppeteer.launch({
    executablePath: CHROMIUM,
    headless: true,
    // Offline and quiet: no sandbox (root in CI), no GPU, nothing that phones home.
    args: ['--headless=new', '--autoplay-policy=no-user-gesture-required', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
           '--disable-background-networking', '--disable-component-update', '--disable-sync',
           '--disable-default-apps', '--disable-extensions', '--mute-audio', `--user-data-dir=${profile}`],
  });
  try {
    for (let i = 0; i < args.pages.length; ++i) {
      const r = await checkPage(browser, args.pages[i], args, i);
      console.log(`${path.relative(process.cwd(), args.pages[i])}: ${r.runs} runs, ${r.images} images, ` +
                  `${r.videos} videos, ${r.errata} erratum links checked`);
    }
  } finally {
    await browser.close();
    if (!args.profile) fs.rmSync(profile, { recursive: true, force: true });
  }
  for (const name of args.expectFailed) check(args.seenFailed.has(name), `the failed run ${name} is on no page`);
  if (args.screenshot) console.log(`screenshot: ${args.screenshot}`);
  if (failures.length) {
    for (const f of failures) console.error(`FAIL ${f}`);
    process.exit(1);
  }
  console.log('report pages: all checks passed');
}

main().catch((e) => {
  console.error(`report_test: ${e.stack ?? e}`);
  process.exit(1);
});
