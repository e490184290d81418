/* A page-computed explorer: sliders over a linear model's parameters (and the scenario's
 * speed and road class), and at every move the model's modes, frequency responses, time
 * responses, road PSDs and RMS values recomputed in the page (LinearKernel, RoadKernel) and
 * drawn with uPlot. Built by bondgraph_teach.views.page_figure, which supplies `config` (see
 * there) and the model function generated from the derived equations. With `config.design`
 * that function gives the plant with its actuators, and every move first designs the LQR
 * gain and closes the loop (RiccatiKernel.designedModel). Works with no kernel and no
 * network: everything it needs is inlined.
 */
(function (root) {
  "use strict";
  const PREFIXES = [[1e9, "G"], [1e6, "M"], [1e3, "k"], [1, ""], [1e-3, "m"], [1e-6, "µ"]];
  const COLOURS = ["#1f6fd1", "#c0392b", "#2e7d32", "#e67e22", "#7b3fa0", "#555555"];
  const FONT = "13px system-ui, sans-serif";

  /* 16000, "N/m" -> "16 kN/m"; masses stay in kg, lengths in m, angles in deg. */
  function engineering(value, unit) {
    if (!isFinite(value)) return String(value) + (unit ? " " + unit : "");
    if (value === 0) return "0" + (unit ? " " + unit.replace(/ /g, "\u00b7") : "");
    const plain = ["kg", "m", "", "deg", "%", "m/s", "m/s²"].includes(unit) || /\^/.test(unit);
    let scale = 1, prefix = "";
    if (!plain) {
      for (const [s, p] of PREFIXES) {
        if (Math.abs(value) >= s) { scale = s; prefix = p; break; }
      }
    }
    const x = value / scale;
    const digits = Math.abs(x) >= 100 ? 0 : Math.abs(x) >= 10 ? 1 : 2;
    let text = x.toFixed(digits);
    if (text.includes(".")) text = text.replace(/0+$/, "").replace(/\.$/, "");
    return text + (unit ? " " + prefix + unit.replace(/ /g, "\u00b7") : "");
  }

  function sliderValue(spec, position) {
    if (spec.options) return spec.options[position];
    const f = position / spec.steps;
    return spec.scale === "log" ? spec.lo * Math.pow(spec.hi / spec.lo, f)
                                : spec.lo + (spec.hi - spec.lo) * f;
  }

  function sliderPosition(spec, value) {
    if (spec.options) return spec.options.indexOf(value);
    const f = spec.scale === "log" ? Math.log(value / spec.lo) / Math.log(spec.hi / spec.lo)
                                   : (value - spec.lo) / (spec.hi - spec.lo);
    return Math.round(f * spec.steps);
  }

  /* The rows of the modes table: an oscillatory pair gives its undamped natural frequency
   * and damping ratio; when exactly two real poles remain, they are one overdamped mode
   * (lambda1 lambda2 = omega_n^2, lambda1 + lambda2 = -2 zeta omega_n, zeta > 1); other
   * real poles give their time constants. */
  function modeRows(modes) {
    const rows = [];
    const real = modes.filter((m) => m.kind === "real");
    for (const m of modes) {
      if (m.kind === "oscillatory") rows.push(["oscillatory", m.frequencyHz, m.dampingRatio]);
    }
    if (real.length === 2 && real[0].re < 0 && real[1].re < 0) {
      const wn = Math.sqrt(real[0].re * real[1].re);
      rows.push(["overdamped (two real poles, time constants " +
                 real.map((m) => engineering(m.timeConstant, "s")).join(", ") + ")",
                 wn / (2 * Math.PI), -(real[0].re + real[1].re) / (2 * wn)]);
    } else {
      for (const m of real) {
        rows.push([`real pole, time constant ${engineering(m.timeConstant, "s")}`, null, null]);
      }
    }
    return rows;
  }

  /* The modes table: rebuilt when its rows change in number, otherwise only its text. */
  function modesUpdate(box, modes) {
    const rows = modeRows(modes), trs = box.querySelectorAll("tbody tr");
    if (trs.length !== rows.length) { box.innerHTML = modesHtml(modes); return; }
    rows.forEach(([kind, f, zeta], k) => {
      const cells = trs[k].children;
      const text = [kind, f === null ? "\u2014" : `${f.toFixed(2)} Hz`,
                    zeta === null ? "\u2014" : zeta.toFixed(3)];
      text.forEach((t, j) => { if (cells[j].textContent !== t) cells[j].textContent = t; });
    });
  }

  function modesHtml(modes) {
    const body = modeRows(modes).map(([kind, f, zeta]) => `<tr><td>${kind}</td><td>` +
      (f === null ? "&mdash;" : `${f.toFixed(2)} Hz`) + "</td><td>" +
      (zeta === null ? "&mdash;" : zeta.toFixed(3)) + "</td></tr>");
    return "<table class='bgt-modes-table'><thead><tr><th>mode</th><th>natural frequency" +
           "</th><th>damping ratio</th></tr></thead><tbody>" + body.join("") + "</tbody></table>";
  }

  /* A series' line with the points the eye cannot see dropped: in canvas pixels (rounded, as
   * uPlot's own line is), a point is left out when the straight line from the last point kept
   * to the next one passes within TOLERANCE_PX of it (vertically; x only grows). One pass:
   * the slopes from the last point kept that stay within the tolerance of every point since
   * form an interval, and a point outside it starts a new segment. Headless Chromium's
   * software canvas rasterises a 2 px stroke at a cost that grows with its segments, and a
   * 1 px (hairline) stroke several times faster. Measured on quarter_car_2dof (3 charts,
   * 4586 points drawn per move, 1366 with this), side by side in one browser with the moves
   * interleaved, together with the reference curves at 1 px instead of 1.2 px: the canvases'
   * FinalizeFrame 2.45 -> 1.69 ms of main-thread time per move, all main-thread work 8.54 ->
   * 7.70 ms, key press to painted frame (median of 60 moves, six runs) -2 to -20 %, mean
   * -11.5 %. The picture differs by under a pixel (screenshots compared at 1280 px). */
  const TOLERANCE_PX = 0.35;
  function visibleLine(u, seriesIndex, first, last) {
    const xs = u.data[0], ys = u.data[seriesIndex], scale = u.series[seriesIndex].scale;
    const path = new Path2D();
    let x0 = null, y0 = 0, xPrev = 0, yPrev = 0, lo = -Infinity, hi = Infinity;
    for (let i = first; i <= last; i++) {
      const value = ys[i];
      if (value === null || value === undefined || !isFinite(value)) {
        if (x0 !== null && (xPrev !== x0 || yPrev !== y0)) path.lineTo(xPrev, yPrev);
        x0 = null;
        continue;
      }
      const x = Math.round(u.valToPos(xs[i], "x", true));
      const y = Math.round(u.valToPos(value, scale, true));
      if (x0 === null) {
        path.moveTo(x, y); x0 = x; y0 = y; lo = -Infinity; hi = Infinity;
      } else {
        const dx = x - x0;
        if (dx === 0 && y === y0) continue;  // the point kept last, again
        const slope = dx > 0 ? (y - y0) / dx : (y === y0 ? 0 : NaN);
        if (dx <= 0 || !(slope >= lo && slope <= hi)) {
          if (xPrev !== x0 || yPrev !== y0) {
            path.lineTo(xPrev, yPrev); x0 = xPrev; y0 = yPrev;
          }
          lo = -Infinity; hi = Infinity;
          const ex = x - x0;
          if (ex <= 0) { path.lineTo(x, y); x0 = x; y0 = y; }
          else {
            lo = (y - TOLERANCE_PX - y0) / ex; hi = (y + TOLERANCE_PX - y0) / ex;
          }
        } else {
          lo = Math.max(lo, (y - TOLERANCE_PX - y0) / dx);
          hi = Math.min(hi, (y + TOLERANCE_PX - y0) / dx);
        }
      }
      xPrev = x; yPrev = y;
    }
    if (x0 !== null && (xPrev !== x0 || yPrev !== y0)) path.lineTo(xPrev, yPrev);
    return { stroke: path, fill: null, clip: null, band: null, gaps: null, flags: 0 };
  }

  function chart(el, panel, width) {
    const xs = panel.x;
    const xmin = Math.min(...xs), xmax = Math.max(...xs);
    const axis = (label) => ({ label, stroke: "#222", font: FONT, labelFont: FONT, size: 64,
                               grid: { stroke: "#e5e5e5" }, ticks: { stroke: "#bbb" } });
    const series = [{ label: panel.xlabel }];
    panel.labels.forEach((name, k) => {
      const colour = COLOURS[k % COLOURS.length];
      series.push({ label: name, stroke: colour, width: 2, paths: visibleLine });
      if (panel.reference[k]) {
        series.push({ label: name + ", " + (panel.referenceName || "default"),
                      stroke: colour + "99", width: 1, paths: visibleLine,
                      dash: [6, 4] });
      }
    });
    const opts = {
      title: panel.title, width, height: Math.round(Math.min(width * 0.62, 360)),
      scales: { x: { time: false, distr: panel.xlog ? 3 : 1, range: () => [xmin, xmax] },
                y: { distr: panel.ylog ? 3 : 1 } },
      axes: [axis(panel.xlabel), axis(panel.ylabel)],
      legend: { show: true, live: false }, series,
    };
    return new root.uPlot(opts, [xs, ...series.slice(1).map(() => xs.map(() => null))], el);
  }

  function bumpInputs(bump, t, speed) {
    const k = 2 * Math.PI / bump.length, span = bump.length / speed;
    return t.map((time) => bump.on.map((on, i) => {
      const s = time - bump.t0 - bump.offsets[i] / speed;
      return on && s > 0 && s < span ? 0.5 * bump.height * k * speed * Math.sin(k * speed * s)
                                     : 0;
    }));
  }

  /* Everything the panels show, for parameter values p: {modes, curves: [[...]...] per
   * panel, values (RMS), readout}. */
  function evaluate(config, makeModel, p) {
    const K = root.LinearKernel;
    const model = makeModel(p);
    const speed = p.speed === undefined ? config.speed : p.speed;
    const out = { modes: K.modes(model), panels: [], rms: null, signals: {},
                  gain: model.gain || null, riccati: model.riccati || null };
    let road = null, W = null;
    if (config.road) {
      road = root.RoadKernel.roadModel(model, config.road.layout, speed, p);
      const intensity = config.road.unitIntensity[p.road_class || config.road.roadClass] * speed;
      W = new Array(road.m).fill(intensity);
      out.intensity = intensity;
    }
    let response = null;
    const U = config.bump ? bumpInputs(config.bump, config.t, speed) : config.U;
    for (const panel of config.panels) {
      if (panel.kind === "frequency") {
        out.panels.push(panel.rows.map((row) => {
          const re = new Float64Array(panel.x.length), im = new Float64Array(panel.x.length);
          for (const [input, weight] of panel.inputs) {
            const H = K.frequencyResponse(model, panel.x, input, row);
            for (let f = 0; f < re.length; f++) { re[f] += weight * H.re[f]; im[f] += weight * H.im[f]; }
          }
          return Array.from(re, (r, f) => Math.hypot(r, im[f]) * panel.scale);
        }));
      } else if (panel.kind === "psd") {
        out.panels.push(panel.rows.map((row) => {
          const psd = new Float64Array(panel.x.length);
          for (let input = 0; input < road.m; input++) {
            const H = K.frequencyResponse(road, panel.x, input, row);
            for (let f = 0; f < psd.length; f++) psd[f] += 2 * W[input] * (H.re[f] ** 2 + H.im[f] ** 2);
          }
          return Array.from(psd);
        }));
      } else if (panel.kind === "time") {
        if (!response) response = K.timeResponse(model, config.t, U, null);
        out.panels.push(panel.rows.map((row) => response.Y.map((y) => y[row] * panel.scale)));
      } else if (panel.kind === "rms") {
        out.rms = K.meanSquare(road, W, panel.rows).map(Math.sqrt);
        out.panels.push(null);
      }
    }
    for (const [name, row] of Object.entries(config.signals || {})) {
      if (!response) response = K.timeResponse(model, config.t, U, null);
      out.signals[name] = response.Y.map((y) => y[row]);
    }
    out.speed = speed;
    return out;
  }

  function peak(values, sign) {
    let best = sign < 0 ? Infinity : -Infinity;
    for (const v of values) best = sign < 0 ? Math.min(best, v) : sign > 0 ? Math.max(best, v)
                                                                 : Math.max(best, Math.abs(v));
    return best;
  }

  /* The line above the charts: config.readouts, each {kind, ...} (see page_figure.py). */
  function readoutText(config, p, result) {
    return (config.readouts || []).map((r) => {
      if (r.kind === "delay") {
        return `${r.label} ${(1000 * (p[r.wheelbase[0]] + p[r.wheelbase[1]]) / result.speed)
          .toFixed(0)} ms`;
      }
      if (r.kind === "peak") {
        const v = peak(result.signals[r.signal], r.sign) * r.scale;
        return `${r.label} ${engineering(v, r.unit)}`;
      }
      if (r.kind === "lift") {
        const load = r.gravity * r.masses.reduce((s, name) => s + p[name], 0);
        const lowest = peak(result.signals[r.signal], -1);
        const text = `${r.label} ${(100 * (load + lowest) / load).toFixed(0)} % of the static load`;
        return lowest < -load ? text + " \u2014 " + r.warning : text;
      }
      if (r.kind === "rms") {
        return `${r.label} ${engineering(result.rms[r.index] * r.scale, r.unit)}`;
      }
      if (r.kind === "gain") {  // u = -K x, each term in its engineering unit
        if (!result.riccati) return `${r.label} 0 (passive)`;
        return r.label + " " + r.terms.map((t) => {
          const k = result.gain[t.index] * (t.mass ? p[t.mass] : 1);
          return `${t.symbol} ${engineering(k, t.unit)}`;
        }).join(", ");
      }
      if (r.kind === "riccati") {
        if (!result.riccati) return "";
        return `${r.label} ${result.riccati.residual.toExponential(0)} ` +
               `(${result.riccati.newtonSteps} Newton ` +
               `step${result.riccati.newtonSteps === 1 ? "" : "s"})`;
      }
      return "";
    }).join(";  ");
  }

  function rmsHtml(panel, values, reference) {
    const rows = panel.labels.map((label, k) => {
      const ratio = values[k] / reference[k];
      const width = Math.min(ratio / panel.ratioMax, 1) * 100;
      return `<tr><td>${label}</td><td class='bgt-bar-cell'><div class='bgt-bar' style=` +
        `'width:${width.toFixed(1)}%;background:${COLOURS[k % COLOURS.length]}'></div>` +
        `<div class='bgt-bar-ref' style='left:${(100 / panel.ratioMax).toFixed(1)}%'></div>` +
        `</td><td>${engineering(values[k] * panel.scales[k], panel.units[k])}</td>` +
        `<td>\u00d7${ratio.toFixed(2)}</td></tr>`;
    });
    return `<div class='bgt-rms-title'>${panel.title}</div><table class='bgt-rms-table'>` +
      `<thead><tr><th>RMS of</th><th>relative to ${panel.referenceLabel} (dashed line)` +
      `</th><th>value</th><th>ratio</th></tr></thead><tbody>${rows.join("")}</tbody></table>`;
  }

  /* The RMS table: built once, then only its bars and numbers change. */
  function rmsUpdate(box, panel, values, reference) {
    const rows = box.querySelectorAll("tbody tr");
    if (rows.length !== panel.labels.length) {
      box.innerHTML = rmsHtml(panel, values, reference);
      return;
    }
    panel.labels.forEach((label, k) => {
      const ratio = values[k] / reference[k];
      const cells = rows[k].children;
      cells[1].firstChild.style.width = `${(Math.min(ratio / panel.ratioMax, 1) * 100).toFixed(1)}%`;
      cells[2].textContent = engineering(values[k] * panel.scales[k], panel.units[k]);
      cells[3].textContent = `\u00d7${ratio.toFixed(2)}`;
    });
  }

  function BgtPageExplorer(el, config, makePlant) {
    const makeModel = config.design
      ? (p) => root.RiccatiKernel.designedModel(makePlant(p), config.design, p) : makePlant;
    const params = Object.assign({}, config.defaults, config.referenceScenario, config.start);
    const live = el.querySelector(".bgt-page-live");
    const fallback = el.querySelector(".bgt-fallback");
    const sliderBox = el.querySelector(".bgt-sliders");
    const modesBox = el.querySelector(".bgt-modes");
    const readoutBox = el.querySelector(".bgt-readout");
    const chartBox = el.querySelector(".bgt-charts");
    const width = Math.max(300, Math.min(config.width, (el.clientWidth || config.width) - 8));
    const title = document.createElement("strong");
    title.textContent = config.title;
    el.querySelector(".bgt-title").append(title);
    fallback.hidden = true;
    live.hidden = false;
    const panelWidth = width >= 700 ? Math.floor(width / 2) - 10 : width;
    const reference = evaluate(config, makeModel, Object.assign({}, config.defaults,
                                                                config.referenceScenario));
    const charts = config.panels.map((panel) => {
      const box = document.createElement("div");
      box.className = "bgt-chart bgt-chart-" + panel.kind;
      box.style.width = panelWidth + "px";
      chartBox.append(box);
      return panel.kind === "rms" ? { box } : { box, plot: chart(box, panel, panelWidth) };
    });
    for (const spec of config.sliders) {
      const row = document.createElement("label");
      row.className = "bgt-slider";
      const name = document.createElement("span");
      name.className = "bgt-slider-name";
      name.innerHTML = spec.label;
      const input = document.createElement("input");
      input.type = "range"; input.min = 0; input.step = 1;
      input.max = spec.options ? spec.options.length - 1 : spec.steps;
      input.value = sliderPosition(spec, params[spec.name]);
      input.dataset.parameter = spec.name;
      const readout = document.createElement("output");
      const show = () => {
        readout.textContent = spec.options ? spec.format.replace("{}", params[spec.name])
                                           : engineering(params[spec.name], spec.unit);
      };
      show();
      input.addEventListener("input", () => {
        params[spec.name] = sliderValue(spec, Number(input.value));
        show();
        update();  // Chromium delivers a drag's input events at most once per frame
      });
      row.append(name, input, readout);
      sliderBox.append(row);
    }
    function update() {
      const started = root.performance.now();
      const result = evaluate(config, makeModel, params);
      // the charts first: uPlot reads the layout, which is still clean before the text and
      // tables below change it (measured: about 1 ms less per move than the other order)
      config.panels.forEach((panel, k) => {
        if (panel.kind === "rms") return;
        const data = [panel.x];
        result.panels[k].forEach((curve, j) => {
          data.push(curve);
          if (panel.reference[j]) data.push(reference.panels[k][j]);
        });
        charts[k].plot.setData(data);
      });
      modesUpdate(modesBox, result.modes);
      readoutBox.textContent = readoutText(config, params, result);
      config.panels.forEach((panel, k) => {
        if (panel.kind === "rms") rmsUpdate(charts[k].box, panel, result.rms, reference.rms);
      });
      el.bgtUpdates = (el.bgtUpdates || 0) + 1;
      el.bgtLastComputeMs = root.performance.now() - started;
      el.bgtLastResult = result;
    }
    update();
    el.bgtSetParameter = (name, value) => { params[name] = value; update(); };
    return { update, params };
  }

  root.BgtPageExplorer = BgtPageExplorer;
  root.BgtEngineering = engineering;
  root.BgtVisibleLine = visibleLine;
})(typeof globalThis !== "undefined" ? globalThis : this);
