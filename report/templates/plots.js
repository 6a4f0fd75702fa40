// The report's interactive plots: each card's plots drawn by uPlot from the run's
// plots/plot_data.json (embedded in the page by build/tools/report), in step with its rollout.mp4.
//   drag: zoom in on x (y follows the data in view) · shift-drag: pan · double-click: the whole run
//   · click: the video goes to that time · a legend entry: hide or show its series.
// The readout under a plot is every series' value at the cursor, with its unit. While the video
// plays or is scrubbed a line marks its time on every plot of the run. Without uPlot (a build
// without report/web's npm packages) or without script, the PNGs stay.
// window.robosimPlots lists the charts (tests/report/browser/report_test.mjs reads it).
(function () {
  'use strict';
  var charts = window.robosimPlots = [];
  if (typeof uPlot !== 'function') return;

  // Six significant digits, without trailing zeros, an exponent below 1e-3 and from 1e6 on: what the
  // readout shows of a logged value.
  function fmt(v) {
    if (v == null || !isFinite(v)) return '—';
    var r = Number(v.toPrecision(6)), a = Math.abs(r);
    if (a !== 0 && (a < 1e-3 || a >= 1e6)) return r.toExponential(5).replace(/\.?0+e/, 'e');
    return String(r);
  }
  // The unit in a label's brackets ("x [m]" -> "m"), '' for none.
  function unitOf(label) {
    var m = /\[([^\[\]]*)\]\s*$/.exec(label || '');
    return m ? m[1] : '';
  }
  function withUnit(v, unit) {
    return v == null ? '—' : fmt(v) + (unit ? ' ' + unit : '');
  }
  // An axis tick: four significant digits, an exponent for the very small and the very large (the
  // errors of a converged run are 1e-16).
  function tick(v) {
    if (v == null) return '';
    var r = Number(v.toPrecision(4)), a = Math.abs(r);
    return a !== 0 && (a < 1e-3 || a >= 1e5) ? r.toExponential() : String(r);
  }
  var axisTicks = function (u, splits) { return splits.map(tick); };
  // A log axis: a grid line at each decade, a label at every k-th so that at most seven are written.
  function isDecade(v) {
    return v > 0 && Math.abs(Math.log10(v) - Math.round(Math.log10(v))) < 1e-9;
  }
  function decades(u, splits) {
    return splits.map(function (v) { return isDecade(v) ? v : null; });
  }
  function labelledDecades(u, splits) {
    var n = splits.filter(isDecade).length, step = Math.max(1, Math.ceil(n / 7));
    return splits.map(function (v) { return isDecade(v) && Math.round(Math.log10(v)) % step === 0 ? v : null; });
  }
  // An x-y plot's line through its points in their order (uPlot's own line assumes x only grows).
  function xyPath(u, sidx) {
    var xs = u.data[sidx][0], ys = u.data[sidx][1], path = new Path2D(), pen = false;
    for (var i = 0; i < xs.length; ++i) {
      if (xs[i] == null || ys[i] == null) { pen = false; continue; }
      var x = u.valToPos(xs[i], 'x', true), y = u.valToPos(ys[i], 'y', true);
      if (pen) path.lineTo(x, y); else path.moveTo(x, y);
      pen = true;
    }
    return { stroke: path, fill: null, clip: null, flags: 0 };
  }
  // A y axis as wide as its longest tick label.
  var axisSize = function (u, values) {
    var n = 0;
    (values || []).forEach(function (v) { n = Math.max(n, String(v).length); });
    return 30 + 7 * n;
  };
  // The PNGs' line styles: desired dashed, closed form dotted (round dots, wider, so that they show
  // on a measured curve they lie on), and the legend's marker drawn the same way.
  var DASH = { dashed: [8, 5], dotted: [0.5, 5] };
  var MARKER = { dashed: 'dashed', dotted: 'dotted' };

  // The run's time at a video time: its trial and the time within it.
  function runTimeAt(video, timeline) {
    var trials = timeline.trials, vt = video.currentTime;
    if (!trials.length) return null;
    var k = 0;
    while (k + 1 < trials.length && vt >= trials[k + 1].video_start_s) ++k;
    var tr = trials[k];
    var t = Math.max(0, Math.min(tr.duration_s, (vt - tr.video_start_s) / timeline.time_scale));
    return { trial: tr.trial, t: t, run_t: tr.run_start_s + t, index: k };
  }

  // Where on a chart's x the video is (null: it shows another trial, or the x is not time).
  function chartTimeAt(chart, at) {
    if (!at || chart.axis === 'other') return null;
    if (chart.axis === 'run_time') return at.run_t;
    if (chart.trials.length && chart.trials.indexOf(at.trial) < 0) return null;
    return at.t;
  }

  // The video time of a chart's x (a click on it): a run-time x lies in one trial; a time within a
  // trial is in the chart's own trial, else the trial playing if the chart has it, else its first.
  function videoTimeOf(chart, x, video, timeline) {
    var trials = timeline.trials;
    if (!trials.length || chart.axis === 'other') return null;
    var tr = null, t = x;
    if (chart.axis === 'run_time') {
      tr = trials[0];
      for (var k = 0; k < trials.length; ++k) if (x >= trials[k].run_start_s) tr = trials[k];
      t = x - tr.run_start_s;
    } else {
      var now = runTimeAt(video, timeline);
      var want = chart.trials.length === 1 ? chart.trials[0]
        : (now && (chart.trials.length === 0 || chart.trials.indexOf(now.trial) >= 0)) ? now.trial : chart.trials[0];
      tr = trials.filter(function (c) { return c.trial === want; })[0] || trials[0];
    }
    t = Math.max(0, Math.min(tr.duration_s, t));
    var end = isFinite(video.duration) ? video.duration : tr.video_end_s;
    return Math.max(0, Math.min(tr.video_start_s + t * timeline.time_scale, tr.video_end_s - 1e-3, end));
  }

  // The nearest point of a series that has a value at or near the cursor's (a series without a
  // point at every kept x, e.g. a shorter trial, shows its nearest one; none within 32 points: —).
  function nearestValue(u, sidx, idx) {
    var ys = u.data[sidx];
    if (idx == null || ys[idx] != null) return idx;
    for (var d = 1; d <= 32; ++d) {
      if (idx - d >= 0 && ys[idx - d] != null) return idx - d;
      if (idx + d < ys.length && ys[idx + d] != null) return idx + d;
    }
    return null;
  }

  // An x-y plot: the series' point nearest the cursor on the screen.
  function nearestPoint(u, sidx) {
    var xs = u.data[sidx][0], ys = u.data[sidx][1];
    var cx = u.cursor.left, cy = u.cursor.top, best = null, bestD = Infinity;
    if (cx == null || cx < 0) return null;
    for (var i = 0; i < xs.length; ++i) {
      if (xs[i] == null || ys[i] == null) continue;
      var dx = u.valToPos(xs[i], 'x') - cx, dy = u.valToPos(ys[i], 'y') - cy, d = dx * dx + dy * dy;
      if (d < bestD) { bestD = d; best = i; }
    }
    return best;
  }

  function chartSize(holder) {
    var w = Math.max(240, Math.floor(holder.clientWidth));
    return { width: w, height: Math.round(Math.min(360, Math.max(200, w * 0.55))) };
  }

  // uPlot's series and data of one plot: the x (time) first unless it is an x-y path, then each
  // series with its readout in its unit; and the trials the plot's series belong to.
  function seriesOf(p, xy) {
    var series = [xy ? {} : {
      label: p.axis === 'trial_time' ? 't in the trial' : 't',
      value: function (u, v) { return withUnit(v, 's'); }
    }];
    var data = [xy ? null : p.x];
    var trials = [];
    p.series.forEach(function (s, i) {
      var opts = {
        label: s.label || s.column || 'series ' + (i + 1),
        stroke: s.colour,
        width: s.style === 'dotted' ? 3 : 1.5,
        dash: DASH[s.style],
        cap: s.style === 'dotted' ? 'round' : 'butt',
        spanGaps: true,
        points: { show: s.style === 'points' }
      };
      if (xy) {
        var xUnit = unitOf(p.xlabel);
        opts.paths = s.style === 'points' ? function () { return null; } : xyPath;
        opts.values = function (u, sidx, idx) {
          if (idx == null || !u.data || !u.data[sidx]) return { x: '—', y: '—' };  // also at set-up, before the data
          return { x: withUnit(u.data[sidx][0][idx], xUnit), y: withUnit(u.data[sidx][1][idx], s.unit) };
        };
        data.push([s.x, s.y]);
      } else {
        opts.value = function (u, v) { return withUnit(v, s.unit); };
        data.push(s.y);
      }
      if (s.trial != null && trials.indexOf(s.trial) < 0) trials.push(s.trial);
      series.push(opts);
    });
    return { series: series, data: data, trials: trials };
  }

  function makeChart(fig, p, run) {
    var xy = p.axis === 'other';
    var holder = document.createElement('div');
    holder.className = 'iplot';
    fig.insertBefore(holder, fig.firstChild);
    fig.classList.add('has-chart');
    var built = seriesOf(p, xy), series = built.series, data = built.data, trials = built.trials;
    var size = chartSize(holder);
    var chart = { run: run, file: p.file, axis: p.axis, trials: trials, points: xy ? 0 : p.x.length,
                  figure: fig, playhead: null, playheadT: null, playheadTrial: null, uplot: null, paths: [] };
    // A trial's number on an x that counts trials: whole-number ticks.
    var wholeX = xy && p.series.every(function (s) { return s.x.every(function (v) { return v == null || v === Math.round(v); }); });
    var pan = null;
    var opts = {
      title: p.title,
      width: size.width,
      height: size.height,
      mode: xy ? 2 : 1,
      series: series,
      scales: { x: { time: false }, y: p.log_y ? { distr: 3, log: 10 } : {} },
      axes: [{ label: p.xlabel, labelSize: 22, values: axisTicks, incrs: wholeX ? [1, 2, 5, 10, 20, 50, 100, 200, 500, 1000] : undefined },
             p.log_y ? { label: p.ylabel, labelSize: 22, values: axisTicks, size: axisSize, filter: labelledDecades,
                         grid: { filter: decades }, ticks: { filter: decades } }
                     : { label: p.ylabel, labelSize: 22, values: axisTicks, size: axisSize }],
      legend: {
        live: true,
        markers: { dash: function (u, i) { return i > 0 ? MARKER[p.series[i - 1].style] || 'solid' : 'solid'; } }
      },
      cursor: {
        dataIdx: xy ? nearestPoint : nearestValue,
        drag: { x: true, y: xy, setScale: true },
        bind: {
          // Shift-drag pans: the x range moves with the mouse (uPlot's own drag then zooms).
          mousedown: function (u, targ, handler) {
            return function (e) {
              if (e.button !== 0) return;
              if (e.shiftKey && !xy) {
                pan = { x0: e.clientX, min: u.scales.x.min, max: u.scales.x.max };
                return;
              }
              chart.downX = e.clientX;
              chart.downY = e.clientY;
              handler(e);
            };
          }
        }
      },
      hooks: { setScale: [function (u, key) { if (key === 'x') placePlayhead(chart); placeMarkers(chart); }] }
    };
    var u = new uPlot(opts, data, holder);
    chart.uplot = u;
    var line = document.createElement('div');
    line.className = 'playhead';
    line.hidden = true;
    u.over.appendChild(line);
    chart.playhead = line;
    // A path (x-y) whose points have times: a dot where the video is on it.
    if (xy) {
      p.series.forEach(function (s, i) {
        if (!Array.isArray(s.t) || s.t.length !== s.x.length) return;
        var dot = document.createElement('div');
        dot.className = 'marker';
        dot.hidden = true;
        dot.style.borderColor = s.colour;
        u.over.appendChild(dot);
        chart.paths.push({ series: i + 1, s: s, el: dot, idx: null });
      });
    }
    window.addEventListener('mousemove', function (e) {
      if (!pan) return;
      var dx = (e.clientX - pan.x0) / u.over.clientWidth * (pan.max - pan.min);
      u.setScale('x', { min: pan.min - dx, max: pan.max - dx });
    });
    window.addEventListener('mouseup', function () { pan = null; });
    if (typeof ResizeObserver === 'function') {
      new ResizeObserver(function () {
        var s = chartSize(holder);
        if (s.width !== u.width || s.height !== u.height) u.setSize(s);
      }).observe(holder);
    }
    return chart;
  }

  function placePlayhead(chart) {
    var u = chart.uplot, line = chart.playhead;
    if (!u || !line) return;
    var x = chart.playheadT;
    var px = x == null ? NaN : u.valToPos(x, 'x');
    var inside = isFinite(px) && px >= 0 && px <= u.over.clientWidth;
    line.hidden = !inside;
    if (inside) line.style.left = px + 'px';
    // Which trial the video shows, where the plot has several.
    line.textContent = chart.playheadTrial != null ? 'trial ' + chart.playheadTrial : '';
    chart.figure.dataset.playheadT = x == null ? '' : String(x);
  }

  // The point of a path shown at time t: the last at or before it (its times ascend), else the first.
  function pointAt(ts, t) {
    var lo = 0, hi = ts.length - 1;
    if (hi < 0) return null;
    if (t <= ts[0]) return 0;
    while (lo < hi) {
      var mid = (lo + hi + 1) >> 1;
      if (ts[mid] <= t) lo = mid; else hi = mid - 1;
    }
    return lo;
  }

  function placeMarkers(chart) {
    var u = chart.uplot;
    if (!u || !chart.paths.length) return;
    chart.paths.forEach(function (p) {
      var i = p.idx, px = NaN, py = NaN;
      if (i != null) {
        px = u.valToPos(p.s.x[i], 'x');
        py = u.valToPos(p.s.y[i], 'y');
      }
      var inside = isFinite(px) && isFinite(py) && px >= 0 && py >= 0 && px <= u.over.clientWidth && py <= u.over.clientHeight;
      p.el.hidden = !inside;
      if (inside) {
        p.el.style.left = px + 'px';
        p.el.style.top = py + 'px';
      }
    });
    chart.figure.dataset.markerIndex = chart.paths.map(function (p) { return p.idx == null ? '' : String(p.idx); }).join(',');
  }

  // The video drives every chart's playhead (a path's dot); a click on a chart sends the video there.
  function link(video, timeline, runCharts) {
    // No playhead before the video has been played or scrubbed (at 0 it would pass for an axis).
    var engaged = false;
    function update() {
      if (!engaged) return;
      var at = runTimeAt(video, timeline);
      runCharts.forEach(function (c) {
        c.paths.forEach(function (p) {
          // A path of one trial shows the dot while the video shows that trial; one of the run, always.
          var t = !at ? null : p.s.trial != null ? (at.trial === p.s.trial ? at.t : null) : at.run_t;
          p.idx = t == null ? null : pointAt(p.s.t, t);
        });
        placeMarkers(c);
        c.playheadT = chartTimeAt(c, at);
        var several = c.axis === 'run_time' ? timeline.trials.length > 1 : c.trials.length !== 1;
        c.playheadTrial = c.playheadT != null && several && at ? at.trial : null;
        placePlayhead(c);
      });
    }
    ['play', 'seeking'].forEach(function (ev) {
      video.addEventListener(ev, function () { engaged = true; update(); });
    });
    var ticking = false;
    function tick() {
      update();
      if (!video.paused && !video.ended) requestAnimationFrame(tick);
      else ticking = false;
    }
    video.addEventListener('play', function () { if (!ticking) { ticking = true; requestAnimationFrame(tick); } });
    ['seeked', 'seeking', 'timeupdate', 'loadedmetadata', 'pause'].forEach(function (ev) {
      video.addEventListener(ev, update);
    });
    runCharts.forEach(function (c) {
      if (c.axis === 'other') return;
      c.uplot.over.addEventListener('mouseup', function (e) {
        if (e.button !== 0 || c.downX == null) return;
        var moved = Math.abs(e.clientX - c.downX) + Math.abs(e.clientY - c.downY);
        c.downX = null;
        if (moved > 3) return;  // a drag: uPlot zoomed
        var rect = c.uplot.over.getBoundingClientRect();
        var x = c.uplot.posToVal(e.clientX - rect.left, 'x');
        // Not at once: the first click of a double-click (the whole run again) must not move the video.
        clearTimeout(c.seekTimer);
        c.seekTimer = setTimeout(function () {
          var vt = videoTimeOf(c, x, video, timeline);
          if (vt != null) video.currentTime = vt;
        }, 300);
      });
      c.uplot.over.addEventListener('dblclick', function () { clearTimeout(c.seekTimer); });
      c.uplot.over.title = 'click: the video goes to this time';
    });
    update();
  }

  document.querySelectorAll('script.plot-data').forEach(function (el) {
    var card = el.closest('article');
    var data;
    try {
      data = JSON.parse(el.textContent);
    } catch (e) {
      return;  // build/tools/report wrote it from a file it checked; a page edited by hand keeps its PNGs
    }
    var runCharts = [];
    (data.plots || []).forEach(function (p) {
      var fig = null;
      card.querySelectorAll('figure.plot').forEach(function (f) { if (f.dataset.file === p.file) fig = f; });
      if (!fig || !Array.isArray(p.series)) return;
      var c = makeChart(fig, p, card.dataset.run);
      runCharts.push(c);
      charts.push(c);
    });
    var video = card.querySelector('video');
    if (video && data.video && runCharts.length) link(video, data.video, runCharts);
  });
})();
