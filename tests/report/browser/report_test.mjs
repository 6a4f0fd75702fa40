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
// --plots-screenshot: one card's video and interactive plots, the video scrubbed, the cursor on a plot.
//
//   node report_test.mjs [--screenshot PNG] [--plots-screenshot PNG] [--profile DIR] [--expect-failed RUN]... PAGE.html...
import { execFileSync } from 'node:child_process';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));
const CHROMIUM = '/usr/bin/chromium';

function parseArgs(argv) {
  const a = { screenshot: null, plotsScreenshot: null, profile: null, expectFailed: [], pages: [] };
  for (let i = 0; i < argv.length; ++i) {
    if (argv[i] === '--screenshot') a.screenshot = argv[++i];
    else if (argv[i] === '--plots-screenshot') a.plotsScreenshot = argv[++i];
    else if (argv[i] === '--profile') a.profile = argv[++i];
    else if (argv[i] === '--expect-failed') a.expectFailed.push(argv[++i]);
    else if (argv[i].startsWith('--')) throw new Error(`unknown option ${argv[i]}`);
    else a.pages.push(path.resolve(argv[i]));
  }
  if (a.pages.length === 0) throw new Error('usage: node report_test.mjs [--screenshot PNG] [--plots-screenshot PNG] [--profile DIR] [--expect-failed RUN]... PAGE.html...');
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

// log.csv as columns of numbers (the header's names), with each row's trial (1-based in the file).
function readLog(file) {
  const lines = fs.readFileSync(file, 'utf8').split('\n').filter((l) => l.length > 0);
  const names = lines[0].split(',');
  const cols = Object.fromEntries(names.map((n) => [n, []]));
  for (let i = 1; i < lines.length; ++i) {
    const f = lines[i].split(',');
    names.forEach((n, k) => cols[n].push(Number(f[k])));
  }
  return cols;
}

// The rows of log.csv at time x of a chart: a run-time x lies in one trial (trials one after
// another, each as long as its last t); a time within a trial is that trial's (1, 2, ... as in
// log.csv and plot_data.json).
function logRowsAt(log, x, trial) {
  const rows = [];
  const tol = 1e-8 * Math.max(1, Math.abs(x));
  let trialOf = trial, tIn = x;
  if (trial == null) {
    let start = 0;
    const ends = new Map();
    log.trial.forEach((k, r) => ends.set(k, log.t[r]));
    for (const [k, len] of [...ends.entries()].sort((a, b) => a[0] - b[0])) {
      if (x >= start - tol) { trialOf = k; tIn = x - start; }
      start += len;
    }
  }
  for (let r = 0; r < log.t.length; ++r) {
    if (log.trial[r] === trialOf && Math.abs(log.t[r] - tIn) <= tol) rows.push(r);
  }
  return rows;
}

// The video time of a chart's x by plot_data.json's video trials (the contract the page implements).
function videoTimeOfX(video, axis, x, trial) {
  let tr = video.trials[0], t = x;
  if (axis === 'run_time') {
    for (const c of video.trials) if (x >= c.run_start_s) tr = c;
    t = x - tr.run_start_s;
  } else {
    tr = video.trials.find((c) => c.trial === trial) ?? tr;
  }
  return tr.video_start_s + Math.min(t, tr.duration_s) * video.time_scale;
}
function timeOfVideo(video, vt) {
  let k = 0;
  while (k + 1 < video.trials.length && vt >= video.trials[k + 1].video_start_s) ++k;
  const tr = video.trials[k];
  const t = Math.max(0, Math.min(tr.duration_s, (vt - tr.video_start_s) / video.time_scale));
  return { trial: tr.trial, t, run_t: tr.run_start_s + t };
}

// The interactive plots of one page: every chart drawn from its run's plots/plot_data.json (series
// and points), the readout under the cursor against log.csv, the playhead in step with the video,
// a click on a chart seeking the video, drag-to-zoom, double-click back and the legend's toggle.
// thorough: every hover, scrub, play, click, drag and legend toggle (the index page); else the charts,
// their points and one hover each (a single run's page: the same runs and the same plots.js as on the
// index, checked there in full).
async function checkPlots(page, file, tag, args, thorough) {
  const cards = await page.$$eval('article.card', (cs) => cs.map((c) => ({ run: c.dataset.run,
    summary: c.querySelector('a[href$="summary.json"]')?.getAttribute('href'),
    figures: [...c.querySelectorAll('figure.plot')].map((f) => f.dataset.file),
    hasVideo: !!c.querySelector('video') })));
  let charts = 0, hovers = 0, compared = 0, seeks = 0, playheads = 0, dots = 0, dotsShown = 0, timedPaths = 0;
  let gesturesChecked = false;
  for (const card of cards) {
    if (!card.summary || card.figures.length === 0) continue;
    const dir = path.dirname(fileURLToPath(new URL(card.summary, pathToFileURL(file))));
    const data = JSON.parse(fs.readFileSync(path.join(dir, 'plots', 'plot_data.json'), 'utf8'));
    const summary = readSummary(path.join(dir, 'summary.json'));
    const log = readLog(path.join(dir, 'log.csv'));
    const shown = await page.evaluate((run) => window.robosimPlots.filter((c) => c.run === run).map((c) => ({
      file: c.file, axis: c.axis, series: c.uplot.series.length - 1,
      points: c.axis === 'other' ? c.uplot.data.slice(1).map((d) => d[0].length) : c.uplot.data.map((d) => d.length),
      // Pixels the chart drew that are not white (the canvas is not blank).
      inked: (() => {
        const ctx = c.uplot.ctx, w = ctx.canvas.width, h = ctx.canvas.height, px = ctx.getImageData(0, 0, w, h).data;
        let n = 0;
        for (let i = 0; i < px.length; i += 4) n += px[i + 3] > 0 && (px[i] < 200 || px[i + 1] < 200 || px[i + 2] < 200);
        return n;
      })() })), card.run);
    check(shown.length === data.plots.length && shown.length === card.figures.length,
          `${tag}: ${card.run}: ${shown.length} interactive plots for ${data.plots.length} in plot_data.json and ${card.figures.length} PNGs`);
    for (const p of data.plots) {
      const c = shown.find((x) => x.file === p.file);
      if (!check(c, `${tag}: ${card.run}: no interactive plot of ${p.file}`)) continue;
      ++charts;
      check(c.series === p.series.length, `${tag}: ${card.run}/${p.file}: ${c.series} series drawn, ${p.series.length} in the data`);
      if (p.axis === 'other') {
        p.series.forEach((s, i) => check(c.points[i] === s.x.length && s.x.length > 1,
          `${tag}: ${card.run}/${p.file}: series ${i} has ${c.points[i]} points drawn, ${s.x.length} in the data`));
      } else {
        check(p.x.length > 10 && c.points.every((n) => n === p.x.length),
              `${tag}: ${card.run}/${p.file}: ${JSON.stringify(c.points)} points drawn, ${p.x.length} in the data`);
      }
      check(c.inked > 500, `${tag}: ${card.run}/${p.file}: the chart is blank (${c.inked} inked pixels)`);
    }
    // An x-y plot's line goes through its points, in their order: at 12 of each solid series' points
    // the canvas holds the series' colour within 2 px (a dashed or dotted one may have a gap there).
    for (const p of data.plots.filter((q) => q.axis === 'other')) {
      const missed = await page.evaluate((run, f, solid) => {
        const c = window.robosimPlots.find((x) => x.run === run && x.file === f);
        const u = c.uplot, ctx = u.ctx, out = [];
        for (let si = 1; si < u.series.length; ++si) {
          if (!solid[si - 1]) continue;
          const [xs, ys] = u.data[si];
          const want = u.series[si].stroke(u, si);
          const rgb = [1, 3, 5].map((k) => parseInt(want.slice(k, k + 2), 16));
          for (let k = 0; k < 12; ++k) {
            const i = Math.round((k + 0.5) * (xs.length - 1) / 12);
            if (xs[i] == null || ys[i] == null) continue;
            const cx = Math.round(u.valToPos(xs[i], 'x', true)), cy = Math.round(u.valToPos(ys[i], 'y', true));
            const px = ctx.getImageData(cx - 2, cy - 2, 5, 5).data;
            let near = false;
            for (let j = 0; j < px.length; j += 4) {
              near ||= Math.abs(px[j] - rgb[0]) + Math.abs(px[j + 1] - rgb[1]) + Math.abs(px[j + 2] - rgb[2]) < 90;
            }
            if (!near) out.push(`series ${si} point ${i} (${xs[i]}, ${ys[i]})`);
          }
        }
        return out;
      }, card.run, p.file, p.series.map((q) => q.style === 'solid'));
      check(missed.length === 0, `${tag}: ${card.run}/${p.file}: the line misses its points: ${missed.slice(0, 3).join('; ')}`);
    }

    // Hovering: the readout of every logged series is log.csv's value at the cursor's time, with its unit.
    for (const p of data.plots.filter((q) => q.axis !== 'other')) {
      for (const frac of thorough ? [0.23, 0.51, 0.87] : [0.51]) {
        const r = await page.evaluate((run, f, frac) => {
          const c = window.robosimPlots.find((x) => x.run === run && x.file === f);
          c.figure.scrollIntoView({ block: 'center' });
          const o = c.uplot.over.getBoundingClientRect();
          return { x: o.left + frac * o.width, y: o.top + o.height / 2 };
        }, card.run, p.file, frac);
        await page.mouse.move(r.x, r.y);
        const read = await page.evaluate((run, f) => {
          const c = window.robosimPlots.find((x) => x.run === run && x.file === f);
          const u = c.uplot;
          const cells = [...c.figure.querySelectorAll('.u-legend .u-series')].map((tr) => tr.querySelector('.u-value')?.textContent ?? '');
          return { idxs: [...u.legend.idxs], xs: u.legend.idxs.map((i) => (i == null ? null : u.data[0][i])), cells };
        }, card.run, p.file);
        ++hovers;
        p.series.forEach((s, i) => {
          const text = read.cells[i + 1], x = read.xs[i + 1];
          if (!check(x != null && text && text !== '—', `${tag}: ${card.run}/${p.file}: no readout of '${s.label}' at ${Math.round(frac * 100)} % of the plot ('${text}')`)) return;
          const unit = s.column && summary.units ? summary.units[s.column] ?? '' : s.unit;
          check(unit === '' ? !/ /.test(text.trim()) : text.endsWith(' ' + unit), `${tag}: ${card.run}/${p.file}: the readout '${text}' of '${s.label}' lacks its unit '${unit}'`);
          if (!s.column) return;
          const value = Number.parseFloat(text);
          const rows = logRowsAt(log, x, s.trial);
          if (!check(rows.length > 0, `${tag}: ${card.run}/${p.file}: log.csv has no row of ${s.column} at t = ${x}`)) return;
          const ok = rows.some((row) => {
            const v = p.log_y ? Math.abs(log[s.column][row]) : log[s.column][row];
            return Math.abs(value - v) <= 2e-5 * Math.abs(v) + 1e-300;
          });
          ++compared;
          check(ok, `${tag}: ${card.run}/${p.file}: at t = ${x} the readout of ${s.column} is ${text}, log.csv has ${rows.map((row) => log[s.column][row]).join(' or ')}`);
        });
      }
    }
    await page.mouse.move(0, 0);

    if (!thorough || !card.hasVideo || !data.video) continue;
    const timeCharts = data.plots.filter((q) => q.axis !== 'other');
    // The video's length is the timeline's.
    const duration = await page.evaluate((run) => document.querySelector(`article.card[data-run="${run}"] video`).duration, card.run);
    const last = data.video.trials[data.video.trials.length - 1];
    check(Math.abs(duration - last.video_end_s) <= 1.5 / data.video.fps,
          `${tag}: ${card.run}: the video lasts ${duration} s, plot_data.json's trials ${last.video_end_s} s`);
    // Scrubbing, then playing: the playhead of every time plot follows the video.
    const playheadState = () => page.evaluate((run) => ({
      at: document.querySelector(`article.card[data-run="${run}"] video`).currentTime,
      charts: window.robosimPlots.filter((c) => c.run === run && c.axis !== 'other').map((c) => ({
        file: c.file, t: c.figure.dataset.playheadT === '' ? null : Number(c.figure.dataset.playheadT),
        hidden: c.playhead.hidden, left: parseFloat(c.playhead.style.left), label: c.playhead.textContent })) }), card.run);
    const seekTo = (vt) => page.evaluate((run, vt) => new Promise((res) => {
      const v = document.querySelector(`article.card[data-run="${run}"] video`);
      v.pause();
      v.addEventListener('seeked', () => requestAnimationFrame(() => res(v.currentTime)), { once: true });
      setTimeout(() => res(v.currentTime), 5000);
      v.currentTime = vt;
    }), card.run, vt);
    const expectPlayheads = async (what) => {
      const st = await playheadState();
      const at = timeOfVideo(data.video, st.at);
      for (const q of timeCharts) {
        const c = st.charts.find((x) => x.file === q.file);
        const trials = [...new Set(q.series.map((s) => s.trial).filter((k) => k != null))];
        const want = q.axis === 'run_time' ? at.run_t : trials.length && !trials.includes(at.trial) ? null : at.t;
        ++playheads;
        if (want == null) {
          check(c.t == null && c.hidden, `${tag}: ${card.run}/${q.file}: ${what}: the playhead shows t = ${c.t} while the video is in trial ${at.trial}, which the plot does not show`);
          continue;
        }
        if (!check(c.t != null && Math.abs(c.t - want) <= 1e-6 * Math.max(1, want),
                   `${tag}: ${card.run}/${q.file}: ${what}: the playhead is at t = ${c.t}, the video (${st.at} s) at t = ${want}`)) continue;
        const px = await page.evaluate((run, f, t) => window.robosimPlots.find((x) => x.run === run && x.file === f).uplot.valToPos(t, 'x'), card.run, q.file, want);
        check(!c.hidden && Math.abs(c.left - px) <= 1, `${tag}: ${card.run}/${q.file}: ${what}: the playhead line is at ${c.left} px, t = ${want} is at ${px} px`);
        // A plot of several trials says which one the video shows.
        const several = q.axis === 'run_time' ? data.video.trials.length > 1 : trials.length !== 1;
        check(c.label === (several ? `trial ${at.trial}` : ''), `${tag}: ${card.run}/${q.file}: ${what}: the playhead reads '${c.label}' in trial ${at.trial}`);
      }
      // A path (x-y) whose points have times: its dot on the point the video shows (the last at or
      // before the video's time; none while the video shows another trial than the path's), 1 px.
      for (const q of data.plots.filter((p) => p.axis === 'other')) {
        const timed = q.series.filter((s) => Array.isArray(s.t));
        if (!timed.length) continue;
        timedPaths += timed.length;
        const got = await page.evaluate((run, f) => window.robosimPlots.find((x) => x.run === run && x.file === f).paths.map((p) =>
          ({ idx: p.idx, hidden: p.el.hidden, left: parseFloat(p.el.style.left), top: parseFloat(p.el.style.top) })), card.run, q.file);
        check(got.length === timed.length, `${tag}: ${card.run}/${q.file}: ${got.length} dots for ${timed.length} timed paths`);
        for (let k = 0; k < Math.min(got.length, timed.length); ++k) {
          const s = timed[k], g = got[k];
          const want = s.trial != null ? (at.trial === s.trial ? at.t : null) : at.run_t;
          ++dots;
          if (want == null) {
            check(g.idx == null && g.hidden, `${tag}: ${card.run}/${q.file}: ${what}: the dot of '${s.label}' (trial ${s.trial}) shows while the video is in trial ${at.trial}`);
            continue;
          }
          const eps = 1e-6 * Math.max(1, want);
          if (!check(g.idx != null && (g.idx === 0 || s.t[g.idx] <= want + eps) && (g.idx + 1 === s.t.length || s.t[g.idx + 1] > want - eps),
                     `${tag}: ${card.run}/${q.file}: ${what}: the dot of '${s.label}' is on point ${g.idx} (t = ${s.t[g.idx]}), the video at t = ${want}`)) continue;
          const xy = await page.evaluate((run, f, x, y) => {
            const u = window.robosimPlots.find((c) => c.run === run && c.file === f).uplot;
            return [u.valToPos(x, 'x'), u.valToPos(y, 'y')];
          }, card.run, q.file, s.x[g.idx], s.y[g.idx]);
          if (check(!g.hidden && Math.abs(g.left - xy[0]) <= 1 && Math.abs(g.top - xy[1]) <= 1,
                    `${tag}: ${card.run}/${q.file}: ${what}: the dot is at (${g.left}, ${g.top}) px, its point at (${xy[0]}, ${xy[1]}) px`)) ++dotsShown;
        }
      }
      return st.at;
    };
    await seekTo(0.4 * duration);
    await expectPlayheads('scrubbed to 40 %');
    const before = await page.evaluate((run) => document.querySelector(`article.card[data-run="${run}"] video`).currentTime, card.run);
    await page.evaluate((run) => {
      const v = document.querySelector(`article.card[data-run="${run}"] video`);
      v.muted = true;
      return v.play().then(() => new Promise((r) => setTimeout(r, 700))).then(() => v.pause());
    }, card.run);
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
    const after = await expectPlayheads('played 0.7 s');
    check(after > before + 0.2, `${tag}: ${card.run}: the video did not play (${before} s -> ${after} s)`);
    await seekTo(0.93 * duration);  // the last trial, where a path of it shows its dot
    await expectPlayheads('scrubbed to 93 %');

    // A click on each time plot seeks the video to the time under it; a drag zooms, double-click restores.
    for (const q of timeCharts) {
      const trials = [...new Set(q.series.map((s) => s.trial).filter((k) => k != null))];
      const pos = await page.evaluate((run, f) => {
        const c = window.robosimPlots.find((x) => x.run === run && x.file === f);
        c.figure.scrollIntoView({ block: 'center' });
        const o = c.uplot.over.getBoundingClientRect(), u = c.uplot;
        const px = Math.round(0.62 * o.width);
        return { x: o.left + px, y: o.top + o.height / 2, t: u.posToVal(px, 'x'), left: o.left, width: o.width,
                 min: u.scales.x.min, max: u.scales.x.max };
      }, card.run, q.file);
      const now = timeOfVideo(data.video, await page.evaluate((run) => document.querySelector(`article.card[data-run="${run}"] video`).currentTime, card.run));
      // The trial a click means: the plot's own, else the one playing if the plot shows it, else the plot's first.
      const trial = trials.length === 1 ? trials[0] : trials.length === 0 || trials.includes(now.trial) ? now.trial : trials[0];
      const seeked = page.evaluate((run) => new Promise((res) => {
        const v = document.querySelector(`article.card[data-run="${run}"] video`);
        v.addEventListener('seeked', () => res(v.currentTime), { once: true });
        setTimeout(() => res(null), 5000);
      }), card.run);
      await page.mouse.click(pos.x, pos.y);
      const at = await seeked;
      const want = videoTimeOfX(data.video, q.axis, pos.t, trial);
      ++seeks;
      check(at != null && Math.abs(at - want) <= 1 / data.video.fps + 1e-3,
            `${tag}: ${card.run}/${q.file}: a click at t = ${pos.t} moved the video to ${at} s, not ${want} s`);
      const scale = await page.evaluate((run, f) => { const u = window.robosimPlots.find((x) => x.run === run && x.file === f).uplot; return [u.scales.x.min, u.scales.x.max]; }, card.run, q.file);
      check(scale[0] === pos.min && scale[1] === pos.max, `${tag}: ${card.run}/${q.file}: a click changed the x range`);
    }
    // The gestures of a chart (drag to zoom, shift-drag to pan, double-click, the legend) are plots.js's
    // and the same on every chart: checked on the first card's first time plot.
    if (gesturesChecked) continue;
    gesturesChecked = true;
    const q = timeCharts[0];
    const pos = await page.evaluate((run, f) => {
      const c = window.robosimPlots.find((x) => x.run === run && x.file === f);
      c.figure.scrollIntoView({ block: 'center' });
      const o = c.uplot.over.getBoundingClientRect(), u = c.uplot;
      return { x0: o.left + 0.2 * o.width, x1: o.left + 0.4 * o.width, y: o.top + o.height / 2,
               t0: u.posToVal(0.2 * o.width, 'x'), t1: u.posToVal(0.4 * o.width, 'x'), min: u.scales.x.min, max: u.scales.x.max };
    }, card.run, q.file);
    await page.mouse.move(pos.x0, pos.y);
    await page.mouse.down();
    await page.mouse.move((pos.x0 + pos.x1) / 2, pos.y, { steps: 4 });
    await page.mouse.move(pos.x1, pos.y, { steps: 4 });
    await page.mouse.up();
    const zoomed = await page.evaluate((run, f) => { const u = window.robosimPlots.find((x) => x.run === run && x.file === f).uplot; return [u.scales.x.min, u.scales.x.max]; }, card.run, q.file);
    const span = pos.max - pos.min;
    check(Math.abs(zoomed[0] - pos.t0) <= 0.01 * span && Math.abs(zoomed[1] - pos.t1) <= 0.01 * span,
          `${tag}: ${card.run}/${q.file}: a drag over t = ${pos.t0}..${pos.t1} zoomed to ${zoomed[0]}..${zoomed[1]}`);
    // Shift-drag pans: the range keeps its width and moves with the drag (a fifth of the plot's width
    // leftwards: the time a fifth of the range later comes under the mouse).
    await page.keyboard.down('Shift');
    await page.mouse.move(pos.x1, pos.y);
    await page.mouse.down();
    await page.mouse.move((pos.x0 + pos.x1) / 2, pos.y, { steps: 4 });
    await page.mouse.move(pos.x0, pos.y, { steps: 4 });
    await page.mouse.up();
    await page.keyboard.up('Shift');
    const panned = await page.evaluate((run, f) => { const u = window.robosimPlots.find((x) => x.run === run && x.file === f).uplot; return [u.scales.x.min, u.scales.x.max]; }, card.run, q.file);
    const width = zoomed[1] - zoomed[0], shift = panned[0] - zoomed[0];
    check(Math.abs(panned[1] - panned[0] - width) <= 1e-6 * span && Math.abs(shift - 0.2 * width) <= 0.02 * width,
          `${tag}: ${card.run}/${q.file}: a shift-drag leftwards over ${width} s moved the range ${zoomed} to ${panned}`);
    const videoAt = () => page.evaluate((run) => document.querySelector(`article.card[data-run="${run}"] video`).currentTime, card.run);
    const beforeDouble = await videoAt();
    // Two clicks, the second a double-click (detail 2), as a mouse sends them.
    await page.mouse.click(pos.x0 + 0.3 * (pos.x1 - pos.x0), pos.y, { count: 2 });
    await new Promise((r) => setTimeout(r, 600));
    const afterDouble = await videoAt();
    check(Math.abs(afterDouble - beforeDouble) < 1e-6, `${tag}: ${card.run}/${q.file}: a double-click moved the video (${beforeDouble} s -> ${afterDouble} s)`);
    const restored = await page.evaluate((run, f) => { const u = window.robosimPlots.find((x) => x.run === run && x.file === f).uplot; return [u.scales.x.min, u.scales.x.max]; }, card.run, q.file);
    check(Math.abs(restored[0] - pos.min) <= 1e-9 * span && Math.abs(restored[1] - pos.max) <= 1e-9 * span,
          `${tag}: ${card.run}/${q.file}: a double-click did not restore the whole run (${restored})`);
    // The legend: a click hides a series, another shows it again.
    const toggled = await page.evaluate(async (run, f) => {
      const c = window.robosimPlots.find((x) => x.run === run && x.file === f);
      const entry = c.figure.querySelectorAll('.u-legend .u-series')[1].querySelector('th');
      entry.click();
      const hidden = c.uplot.series[1].show;
      entry.click();
      return [hidden, c.uplot.series[1].show];
    }, card.run, q.file);
    check(toggled[0] === false && toggled[1] === true, `${tag}: ${card.run}/${q.file}: the legend does not toggle its series (${toggled})`);
  }
  check(timedPaths === 0 || dotsShown > 0, `${tag}: no path's dot was seen on its point (${timedPaths} checks of timed paths)`);
  return { charts, hovers, compared, seeks, playheads, dots };
}

// The first card with a video and plots: its video at 45 %, the cursor at 30 % of its first plot.
async function plotsScreenshot(page, out) {
  const run = await page.evaluate(() => window.robosimPlots.find((c) => c.axis !== 'other' && c.figure.closest('article').querySelector('video'))?.run);
  if (!run) return;
  // The region (video to the last plot) inside a viewport tall enough for it, so that the capture
  // needs no relayout and the cursor stays where it was put.
  const height = await page.evaluate((run) => {
    const card = document.querySelector(`article.card[data-run="${run}"]`);
    return Math.ceil(card.querySelector('.plots').getBoundingClientRect().bottom - card.querySelector('.media').getBoundingClientRect().top);
  }, run);
  await page.setViewport({ width: 1280, height: height + 40 });
  const box = await page.evaluate((run) => {
    const card = document.querySelector(`article.card[data-run="${run}"]`);
    const chart = window.robosimPlots.find((x) => x.run === run && x.axis !== 'other');
    window.scrollTo(0, card.querySelector('.media').getBoundingClientRect().top + window.scrollY - 20);
    const a = card.querySelector('.media').getBoundingClientRect(), b = card.querySelector('.plots').getBoundingClientRect();
    const c = chart.uplot.over.getBoundingClientRect();
    // The clip in the document's coordinates, the cursor in the viewport's.
    return { x: a.left + window.scrollX, y: a.top + window.scrollY, width: a.width, height: b.bottom - a.top,
             hx: c.left + 0.3 * c.width, hy: c.top + 0.5 * c.height };
  }, run);
  // Seeked once in view, then two animation frames for the frame to be composited (a paused video
  // presents no new frame to requestVideoFrameCallback after a seek in headless Chromium).
  await page.evaluate((run) => new Promise((res) => {
    const v = document.querySelector(`article.card[data-run="${run}"] video`);
    v.addEventListener('seeked', () => requestAnimationFrame(() => requestAnimationFrame(() => res())), { once: true });
    setTimeout(res, 3000);
    v.currentTime = 0.45 * v.duration;
  }), run);
  await page.mouse.move(box.hx, box.hy, { steps: 3 });
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  await page.screenshot({ path: out, captureBeyondViewport: false, clip: { x: box.x, y: box.y, width: box.width, height: box.height } });
  await page.setViewport({ width: 1280, height: 900 });
  console.log(`plots screenshot: ${out} (${run})`);
}

async function checkPage(context, file, args, index) {
  const tag = path.relative(process.cwd(), file);
  check(fs.existsSync(file), `${tag}: the page does not exist`);
  const page = await context.newPage();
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

  // Playing: every video, muted, from the start for a second; the time must advance.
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
    return { src: v.getAttribute('src'), error: null, at: v.currentTime };
  })));
  for (const p of played) {
    check(!p.error && p.at > 0.2, `${tag}: video ${p.src} did not play (at ${p.at} s after 1 s${p.error ? ': ' + p.error : ''})`);
  }
  // The screenshot shows each card's video at the frame it stopped at (not the poster): the viewport
  // is the whole page, since Chromium paints no frame of a video off screen, and each video seeks to
  // where it is so that it presents that frame (two animation frames for it to be composited). The
  // page is painted that large only for this, not while the videos play.
  if (index === 0 && args.screenshot) {
    const fullHeight = await page.evaluate(() => document.documentElement.scrollHeight);
    await page.setViewport({ width: 1280, height: fullHeight });
    await page.evaluate(() => Promise.all([...document.querySelectorAll('video')].map((v) => new Promise((r) => {
      v.addEventListener('seeked', () => requestAnimationFrame(() => requestAnimationFrame(() => r())), { once: true });
      setTimeout(r, 2000);
      v.currentTime = v.currentTime;
    }))));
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

  // The interactive plots (after the screenshot: they seek and play the videos).
  const plots = await checkPlots(page, file, tag, args, index === 0);
  check(plots.charts > 0, `${tag}: no interactive plot on the page`);
  if (index === 0 && args.plotsScreenshot) await plotsScreenshot(page, args.plotsScreenshot);

  // A phone: no sideways scrolling of the page (wide tables scroll inside their own box).
  await page.setViewport({ width: 390, height: 844, deviceScaleFactor: 1, isMobile: true, hasTouch: true });
  const overflow = await page.evaluate(() => document.documentElement.scrollWidth - window.innerWidth);
  check(overflow <= 1, `${tag}: on a 390 px wide phone the page scrolls sideways by ${overflow} px`);
  if (index === 0 && args.screenshot) {
    await page.screenshot({ path: args.screenshot.replace(/\.png$/, '') + '_phone.png', fullPage: true });
  }
  for (const p of problems) check(false, `${tag}: ${p}`);
  await page.close();
  return { images: images.length, videos: sources.length, runs: runs.length, errata: erratumLinks.length, plots };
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
    // The pages side by side, each in a context (a window) of its own, so that each is the visible tab
    // of its window (a background tab gets no animation frames and throttled timers): most of a page's
    // time is waiting for its videos to load, seek and play, which the others' waiting overlaps.
    const results = await Promise.all(args.pages.map(async (file, i) => {
      const context = await browser.createBrowserContext();
      try {
        return await checkPage(context, file, args, i);
      } finally {
        await context.close();
      }
    }));
    for (let i = 0; i < args.pages.length; ++i) {
      const r = results[i];
      console.log(`${path.relative(process.cwd(), args.pages[i])}: ${r.runs} runs, ${r.images} images, ` +
                  `${r.videos} videos, ${r.errata} erratum links checked; ${r.plots.charts} interactive plots, ` +
                  `${r.plots.hovers} hovers (${r.plots.compared} readouts against log.csv), ${r.plots.playheads} playheads, ` +
                  `${r.plots.dots} path dots, ` +
                  `${r.plots.seeks} clicks seeking the video`);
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
