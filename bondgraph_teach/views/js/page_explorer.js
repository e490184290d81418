/* A page-computed explorer: sliders over a linear model's parameters, and at every move
 * the model's modes, frequency responses and time responses recomputed in the page
 * (LinearKernel) and drawn with uPlot. Built by bondgraph_teach.views.page_figure, which
 * supplies `config` (see there) and the model function generated from the derived
 * equations. Works with no kernel and no network: everything it needs is inlined.
 */
(function (root) {
  "use strict";
  const PREFIXES = [[1e9, "G"], [1e6, "M"], [1e3, "k"], [1, ""], [1e-3, "m"], [1e-6, "µ"]];
  const COLOURS = ["#1f6fd1", "#c0392b", "#2e7d32", "#e67e22", "#7b3fa0", "#555555"];

  /* 16000, "N/m" -> "16 kN/m"; masses stay in kg, lengths in m up to 1 km. */
  function engineering(value, unit) {
    if (!isFinite(value)) return String(value) + (unit ? " " + unit : "");
    if (value === 0) return "0" + (unit ? " " + unit : "");
    const plain = unit === "kg" || unit === "m" || unit === "" || /\^/.test(unit);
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
    const f = position / spec.steps;
    return spec.scale === "log" ? spec.lo * Math.pow(spec.hi / spec.lo, f)
                                : spec.lo + (spec.hi - spec.lo) * f;
  }

  function sliderPosition(spec, value) {
    const f = spec.scale === "log" ? Math.log(value / spec.lo) / Math.log(spec.hi / spec.lo)
                                   : (value - spec.lo) / (spec.hi - spec.lo);
    return Math.round(f * spec.steps);
  }

  function modesHtml(modes) {
    const rows = modes.filter((m) => m.kind !== "zero").map((m) => {
      if (m.kind === "oscillatory") {
        return `<tr><td>oscillatory</td><td>${m.frequencyHz.toFixed(2)} Hz</td>` +
               `<td>${m.dampingRatio.toFixed(3)}</td></tr>`;
      }
      return `<tr><td>real (no oscillation)</td><td>time constant ` +
             `${engineering(m.timeConstant, "s")}</td><td>&mdash;</td></tr>`;
    });
    return "<table class='bgt-modes-table'><thead><tr><th>mode</th><th>natural frequency" +
           "</th><th>damping ratio</th></tr></thead><tbody>" + rows.join("") + "</tbody></table>";
  }

  function chart(el, title, xlabel, ylabel, series, xlog, ylog, width, xs) {
    const xmin = Math.min(...xs), xmax = Math.max(...xs);
    const opts = {
      title, width, height: Math.round(width * 0.55),
      scales: { x: { time: false, distr: xlog ? 3 : 1, range: () => [xmin, xmax] },
                y: { distr: ylog ? 3 : 1 } },
      axes: [{ label: xlabel, stroke: "#222", grid: { stroke: "#e5e5e5" } },
             { label: ylabel, stroke: "#222", grid: { stroke: "#e5e5e5" }, size: 60 }],
      legend: { show: true },
      series: [{ label: xlabel }].concat(series.map((name, k) => ({
        label: name, stroke: COLOURS[k % COLOURS.length], width: 2 }))),
    };
    return new root.uPlot(opts, [[0], ...series.map(() => [0])], el);
  }

  function BgtPageExplorer(el, config, makeModel) {
    const K = root.LinearKernel;
    const params = Object.assign({}, config.defaults);
    const live = el.querySelector(".bgt-live");
    const fallback = el.querySelector(".bgt-fallback");
    const sliderBox = el.querySelector(".bgt-sliders");
    const modesBox = el.querySelector(".bgt-modes");
    const width = Math.max(300, Math.min(config.width, (el.clientWidth || config.width) - 8));
    fallback.hidden = true;
    live.hidden = false;
    // two panels side by side on a wide page, one above the other on a phone
    const chartWidth = config.time && config.frequency && width >= 700
      ? Math.floor(width / 2) - 8 : width;
    const fChart = config.frequency ? chart(el.querySelector(".bgt-chart-f"),
      config.frequency.title, "frequency (Hz)", config.frequency.ylabel,
      config.frequency.labels, true, config.frequency.log, chartWidth,
      config.frequency.freqs) : null;
    const tChart = config.time ? chart(el.querySelector(".bgt-chart-t"), config.time.title,
      "time (s)", config.time.ylabel, config.time.labels, false, false, chartWidth,
      config.time.t) : null;
    const readouts = {};
    for (const spec of config.sliders) {
      const row = document.createElement("label");
      row.className = "bgt-slider";
      const name = document.createElement("span");
      name.className = "bgt-slider-name";
      name.innerHTML = spec.label;
      const input = document.createElement("input");
      input.type = "range"; input.min = 0; input.max = spec.steps; input.step = 1;
      input.value = sliderPosition(spec, params[spec.name]);
      input.dataset.parameter = spec.name;
      const readout = document.createElement("output");
      readout.textContent = engineering(params[spec.name], spec.unit);
      readouts[spec.name] = readout;
      input.addEventListener("input", () => {
        params[spec.name] = sliderValue(spec, Number(input.value));
        readout.textContent = engineering(params[spec.name], spec.unit);
        schedule();
      });
      row.append(name, input, readout);
      sliderBox.append(row);
    }
    // Chromium delivers a drag's input events at most once per frame, so each is answered
    // at once: the new picture is drawn before the next frame is painted.
    function schedule() { update(); }
    function update() {
      const started = root.performance.now();
      const model = makeModel(params);
      modesBox.innerHTML = modesHtml(K.modes(model));
      if (fChart) {
        const data = [config.frequency.freqs];
        for (const row of config.frequency.rows) {
          const H = K.frequencyResponse(model, config.frequency.freqs, config.frequency.input, row);
          data.push(Array.from(H.re, (re, k) => Math.hypot(re, H.im[k])));
        }
        fChart.setData(data);
      }
      if (tChart) {
        const r = K.timeResponse(model, config.time.t, config.time.U, null);
        tChart.setData([config.time.t].concat(config.time.rows.map((row) =>
          r.Y.map((y) => y[row] * config.time.scale))));
      }
      el.bgtUpdates = (el.bgtUpdates || 0) + 1;
      el.bgtLastComputeMs = root.performance.now() - started;
    }
    update();
    el.bgtSetParameter = (name, value) => { params[name] = value; update(); };
    return { update, params };
  }

  root.BgtPageExplorer = BgtPageExplorer;
})(typeof globalThis !== "undefined" ? globalThis : this);
