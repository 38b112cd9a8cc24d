// The invsim explorer page: the glue to the engine (invsim.wasm, the crate's explorer module
// compiled to wasm32) and the page around it. The engine takes a JSON request and returns a
// JSON response (src/explorer/mod.rs); this file loads it, turns the URL and the controls into
// requests, and draws the response: plots, summary, advice, the CLI command. Every failure is
// shown in the page (#error), the previous result kept; nothing is thrown to the console.
"use strict";
(() => {
  const $ = (id) => document.getElementById(id);

  // ---- the engine ------------------------------------------------------------------------
  const imports = { env: { invsim_now_ms: () => performance.now() } };
  let module = null;
  let engine = null;

  async function startEngine() {
    if (!module) {
      const response = await fetch("invsim.wasm");
      if (!response.ok) throw new Error(`invsim.wasm: HTTP ${response.status}`);
      module = await WebAssembly.compile(await response.arrayBuffer());
    }
    engine = (await WebAssembly.instantiate(module, imports)).exports;
  }

  // One request to the engine. A trap (a bug in the engine) is answered like any error, and a
  // fresh engine is started for the next request.
  function call(request) {
    if (!engine) return { ok: false, error: "error: the engine is restarting; try again" };
    try {
      const bytes = new TextEncoder().encode(JSON.stringify(request));
      const ptr = engine.invsim_alloc(bytes.length);
      new Uint8Array(engine.memory.buffer, ptr, bytes.length).set(bytes);
      const n = engine.invsim_call(ptr, bytes.length);
      engine.invsim_free(ptr, bytes.length);
      const out = new Uint8Array(engine.memory.buffer, engine.invsim_response_ptr(), n);
      return JSON.parse(new TextDecoder().decode(out));
    } catch (e) {
      engine = null;
      startEngine().catch(() => {});
      return { ok: false, error: `error: the engine stopped (${e}); it has been restarted` };
    }
  }

  // ---- state: the case and its settings, as the URL holds them ----------------------------
  const state = {
    caseName: "paper-5.1a", // a built-in case, or null with caseText
    caseText: null,
    sets: new Map(), // NAME -> VALUE, in the order given (as --set)
    last: null, // the last good response
    cases: [], // the built-in cases: {name, description, vehicle, vehicle_title}
    controlsFor: null, // the case the controls were built for
  };
  window.invsimTimings = []; // {what, ms}: a control moved to plots redrawn, in the page

  function readUrl() {
    const q = new URLSearchParams(location.search);
    if (q.get("case_file")) {
      state.caseText = q.get("case_file");
      state.caseName = null;
    } else if (q.get("case")) {
      state.caseName = q.get("case");
    }
    for (const s of q.getAll("set")) {
      const i = s.indexOf("=");
      // A setting without "=" goes to the engine as it is: its message names it.
      state.sets.set(i < 0 ? s : s.slice(0, i), i < 0 ? null : s.slice(i + 1));
    }
  }

  function setList() {
    return [...state.sets].map(([n, v]) => (v === null ? n : `${n}=${v}`));
  }

  // The link as people write it: ?case=paper-5.1a&set=loop3_peak=45deg ('=' and '/' kept).
  function writeUrl() {
    const enc = (v) => encodeURIComponent(v).replace(/%3D/g, "=").replace(/%2F/g, "/");
    const parts = state.caseText !== null
      ? [`case_file=${enc(state.caseText)}`]
      : [`case=${enc(state.caseName)}`];
    for (const s of setList()) parts.push(`set=${enc(s)}`);
    history.replaceState(null, "", `${location.pathname}?${parts.join("&")}`);
  }

  function request(op) {
    const r = { op, set: setList() };
    if (state.caseText !== null) r.case_text = state.caseText;
    else r.case = state.caseName;
    return r;
  }

  // ---- running and showing -----------------------------------------------------------------
  function showError(resp) {
    const box = $("error");
    const lines = [...(resp.warnings || []), resp.error];
    box.textContent = lines.join("\n");
    box.style.display = "block";
  }

  // The verified run: summary, advice, URL, and the plots unless they are drawn already.
  function run(drawn) {
    const resp = call(request("run"));
    if (!resp.ok) {
      showError(resp);
      return false;
    }
    $("error").style.display = "none";
    state.last = resp;
    // A pasted case of the other vehicle: the picker shows that vehicle and its cases.
    if (resp.vehicle !== $("vehicle-select").value) {
      fillCases(resp.vehicle);
      if (state.caseText !== null) markPasted();
    }
    render(resp, drawn);
    writeUrl();
    return true;
  }

  function render(r, drawn) {
    $("case-title").textContent = r.name;
    $("case-description").textContent = r.description;
    $("summary").textContent = JSON.stringify(r.summary, null, 2);
    $("command").textContent = r.command === r.file_command
      ? r.command
      : `${r.command}\n# or, with the downloaded case file:\n${r.file_command}`;
    $("advice").textContent = r.advice.join("\n");
    $("warnings").textContent = [...r.warnings, ...r.summary.warnings.map((w) => `warning: ${w}`)]
      .join("\n");
    renderSummary(r.summary);
    const key = state.caseText !== null ? state.caseText : state.caseName;
    if (state.controlsFor !== key) {
      buildControls(r.controls);
      state.controlsFor = key;
    }
    if (!drawn) drawPlots(r);
  }

  // Display factors of the summary's SI units.
  const DISPLAY = { rad: [180 / Math.PI, "deg"], "rad/s": [60 / (2 * Math.PI), "rpm"] };
  function shown(v, unit, name) {
    if (v === null || v === undefined) return "";
    let f = 1, u = unit;
    if (unit === "rad") [f, u] = DISPLAY.rad;
    if (unit === "rad/s" && (name === "n" || name === "n_actual")) [f, u] = DISPLAY["rad/s"];
    return `${fmt(v * f)} ${esc(u)}`;
  }
  function fmt(v) {
    const a = Math.abs(v);
    if (a !== 0 && (a < 1e-3 || a >= 1e5)) return v.toExponential(3);
    return Number(v.toPrecision(4)).toString();
  }

  // Text for innerHTML (the names come from a validated case, but a page never trusts that).
  const esc = (t) => String(t).replace(/[&<>"']/g, (ch) => `&#${ch.charCodeAt(0)};`);

  function renderSummary(s) {
    let h = "<table><tr><th>actuator</th><th>range</th><th>limit</th><th>at limit</th></tr>";
    for (const [name, a] of Object.entries(s.actuators)) {
      const at = a.first_at_limit === null
        ? "never"
        : `<span class="limit">${fmt(a.seconds_at_limit)} s, from ${fmt(a.first_at_limit)} s</span>`;
      h += `<tr><td>${esc(name)}</td><td>${shown(a.min, a.unit, name)} .. ${shown(a.max, a.unit, name)}</td>` +
        `<td>${shown(a.limit, a.unit, name)}</td><td>${at}</td></tr>`;
    }
    h += "</table>";
    $("actuators").innerHTML = h;
    let l = "<table><tr><th>loop</th><th>max error</th><th>rms error</th></tr>";
    for (const [name, lp] of Object.entries(s.loops)) {
      l += `<tr><td>${esc(name)} ${esc(lp.output)} &rarr; ${esc(lp.actuator)}</td>` +
        `<td>${shown(lp.max_error, lp.unit, lp.output)}</td><td>${shown(lp.rms_error, lp.unit, lp.output)}</td></tr>`;
    }
    $("loops").innerHTML = l + "</table>";
  }

  // ---- controls ------------------------------------------------------------------------------
  function decimals(step) {
    return Math.max(0, Math.min(10, -Math.floor(Math.log10(step))));
  }

  function buildControls(controls) {
    const box = $("controls");
    box.textContent = "";
    for (const c of controls) {
      const div = document.createElement("div");
      div.className = "control";
      const label = document.createElement("label");
      label.textContent = `${c.label} (${c.name})`;
      const row = document.createElement("div");
      row.className = "row";
      const slider = document.createElement("input");
      slider.type = "range";
      slider.id = `slider-${c.name}`;
      // A control with choices (the internal steps that divide the interval): the slider moves
      // over their indices.
      const choices = c.choices || null;
      const nearest = (v) =>
        choices.reduce((b, x, k) => (Math.abs(x - v) < Math.abs(choices[b] - v) ? k : b), 0);
      if (choices) Object.assign(slider, { min: 0, max: choices.length - 1, step: 1 });
      else Object.assign(slider, { min: c.min, max: c.max, step: c.step });
      label.htmlFor = slider.id;
      const number = document.createElement("input");
      number.type = "number";
      number.id = `value-${c.name}`;
      number.setAttribute("aria-label", `${c.label} [${c.unit || "1"}]`);
      number.step = c.step;
      const value = choices ? c.value : Number(c.value.toFixed(decimals(c.step)));
      slider.value = choices ? nearest(value) : value;
      number.value = value;
      const unit = document.createElement("span");
      unit.className = "unit";
      unit.textContent = c.unit;
      const apply = (text, ev) => {
        const v = Number(text);
        // The engine checks the value; an empty or non-numeric field is sent as typed.
        const shownValue = !Number.isFinite(v) || text === ""
          ? text
          : choices ? String(v) : Number(v.toFixed(decimals(c.step))).toString();
        state.sets.set(c.name, `${shownValue}${c.suffix}`);
        schedule(c.name, ev.timeStamp);
      };
      slider.addEventListener("input", (ev) => {
        number.value = choices ? choices[Number(slider.value)] : slider.value;
        apply(number.value, ev);
      });
      number.addEventListener("change", (ev) => {
        slider.value = choices ? nearest(Number(number.value)) : number.value;
        apply(number.value, ev);
      });
      row.append(slider, number, unit);
      div.append(label, row);
      box.append(div);
    }
  }

  // A move: the run is drawn first (the engine's `plots`), then verified and summarised (its
  // `run` of the same request, which solves nothing again) unless another move came. Moves that
  // arrive during a run are taken together by the next one (the latest value wins).
  let pending = null;
  let verify = null;
  function schedule(what, since) {
    const first = pending === null;
    pending = { what, since: pending ? pending.since : since };
    if (verify !== null) {
      clearTimeout(verify);
      verify = null;
    }
    if (first) setTimeout(() => {
      const p = pending;
      pending = null;
      const start = performance.now();
      const resp = call(request("plots"));
      const engine = performance.now() - start;
      const timing = { what: p.what, ok: resp.ok, engine_ms: engine };
      window.invsimTimings.push(timing);
      if (!resp.ok) {
        showError(resp); // nothing redrawn: the last good result stays
        return;
      }
      drawPlots(resp);
      timing.ms = performance.now() - p.since;
      $("timing").textContent = `${p.what}: plots redrawn in ${timing.ms.toFixed(1)} ms`;
      verify = setTimeout(() => {
        verify = null;
        timing.ok = run(true);
        timing.summary_ms = performance.now() - p.since;
        $("timing").textContent += `, summary in ${timing.summary_ms.toFixed(1)} ms`;
      }, 0);
    }, 0);
  }

  // ---- plots ---------------------------------------------------------------------------------
  const COLOURS = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e"];

  function drawPlots(r) {
    const box = $("plots");
    $("plot-title").textContent = r.title;
    while (box.children.length > r.panels.length) box.lastChild.remove();
    while (box.children.length < r.panels.length) box.append(document.createElement("canvas"));
    r.panels.forEach((p, i) => drawPanel(box.children[i], r.time, p));
  }

  // Ticks at a nice step, each with the decimals the step needs (so neighbours differ).
  function ticks(lo, hi, n) {
    const raw = (hi - lo) / n;
    const p = Math.pow(10, Math.floor(Math.log10(raw)));
    const step = [1, 2, 5, 10].map((m) => m * p).find((s) => s >= raw) || 10 * p;
    const digits = Math.max(0, Math.min(12, Math.ceil(-Math.log10(step) - 1e-9)));
    const out = [];
    for (let k = Math.ceil(lo / step); k * step <= hi + step * 1e-9; k++) {
      const v = k * step;
      const a = Math.abs(v);
      const text = a !== 0 && (a < 1e-3 || a >= 1e5) ? v.toExponential(1) : v.toFixed(digits);
      out.push([v, text === `-${(0).toFixed(digits)}` ? (0).toFixed(digits) : text]);
    }
    return out;
  }

  function drawPanel(canvas, t, panel) {
    const dpr = window.devicePixelRatio || 1;
    const w = canvas.clientWidth || 600, h = 200;
    // (Resized only when the page is: a new backing store per redraw costs more than the lines.)
    if (canvas.width !== Math.round(w * dpr)) canvas.width = Math.round(w * dpr);
    if (canvas.height !== Math.round(h * dpr)) canvas.height = Math.round(h * dpr);
    const g = canvas.getContext("2d");
    g.setTransform(dpr, 0, 0, dpr, 0, 0);
    g.fillStyle = "#fff";
    g.fillRect(0, 0, w, h);
    const [L, R, T, B] = [62, 12, 22, 28];
    // The vertical range, the limits left off it and the overlapping lines come with the panel
    // (the same layout as the PNG's: an axis floor per unit, limits that would flatten the
    // curves marked at the edge instead).
    const layout = panel.layout;
    const lo = layout.lo, hi = layout.hi;
    const x0 = t[0], x1 = t[t.length - 1] > x0 ? t[t.length - 1] : x0 + 1;
    const X = (v) => L + ((v - x0) / (x1 - x0)) * (w - L - R);
    const Y = (v) => T + ((hi - v) / (hi - lo)) * (h - T - B);
    // Time at a limit, shaded.
    g.fillStyle = "rgba(214, 39, 40, 0.15)";
    for (const [a, b] of panel.shaded) g.fillRect(X(a), T, Math.max(1, X(b) - X(a)), h - T - B);
    // Grid and ticks.
    g.strokeStyle = "#e4e4e4";
    g.fillStyle = "#444";
    g.font = "11px sans-serif";
    g.lineWidth = 1;
    g.textAlign = "right";
    g.textBaseline = "middle";
    for (const [v, text] of ticks(lo, hi, 5)) {
      g.beginPath(); g.moveTo(L, Y(v)); g.lineTo(w - R, Y(v)); g.stroke();
      g.fillText(text, L - 4, Y(v));
    }
    g.textAlign = "center";
    g.textBaseline = "top";
    for (const [v, text] of ticks(x0, x1, 8)) {
      g.beginPath(); g.moveTo(X(v), T); g.lineTo(X(v), h - B); g.stroke();
      g.fillText(text, X(v), h - B + 4);
    }
    g.strokeStyle = "#999";
    g.strokeRect(L, T, w - L - R, h - T - B);
    // Lines: limits and requirements thin, grey and dashed.
    let colour = 0;
    const legend = [];
    const offScale = [];
    panel.lines.forEach((line, index) => {
      const style = line.secondary ? "#777" : COLOURS[colour++ % COLOURS.length];
      if (layout.off_scale.includes(index)) {
        offScale.push(line.values.find((v) => v !== null && Number.isFinite(v)));
        return;
      }
      const over = layout.overlaps[index];
      g.strokeStyle = style;
      g.lineWidth = line.secondary ? 1 : 1.6;
      // Over an earlier line it runs on: long dashes, so the one beneath shows through.
      g.setLineDash(line.secondary ? [5, 4] : over !== null ? [9, 6] : []);
      g.beginPath();
      let drawing = false;
      line.values.forEach((v, i) => {
        if (v === null || !Number.isFinite(v)) { drawing = false; return; }
        if (drawing) g.lineTo(X(t[i]), Y(v)); else g.moveTo(X(t[i]), Y(v));
        drawing = true;
      });
      g.stroke();
      g.setLineDash([]);
      const label = over !== null && line.label ? `${line.label} (dashed: on ${panel.lines[over].label})` : line.label;
      if (label) legend.push([label, style, line.secondary]);
    });
    // Limits too far from the curves to draw: a mark at the edge they lie beyond.
    g.fillStyle = "#666";
    g.textAlign = "left";
    g.font = "11px sans-serif";
    let above = 0, below = 0;
    for (const v of offScale) {
      if (v === undefined) continue;
      const up = v > hi;
      const y = up ? T + 3 + 13 * above++ : h - B - 15 - 13 * below++;
      g.textBaseline = "top";
      g.fillText(`${up ? "\u2191" : "\u2193"} limit ${fmt(v)} (off scale)`, L + 4, y);
    }
    // Title, axis label, legend.
    g.fillStyle = "#222";
    g.textAlign = "left";
    g.font = "12px sans-serif";
    g.fillText(`${panel.title}   ${panel.y_label}`, L, 4);
    g.textAlign = "right";
    let y = T + 4;
    if (legend.length) {
      const width = Math.max(...legend.map(([label]) => g.measureText(`- - ${label}`).width));
      g.fillStyle = "rgba(255, 255, 255, 0.85)";
      g.fillRect(w - R - width - 10, T + 1, width + 8, 14 * legend.length + 4);
    }
    for (const [label, style, secondary] of legend) {
      g.fillStyle = style;
      g.fillText(`${secondary ? "- -" : "\u2014"} ${label}`, w - R - 4, y);
      y += 14;
    }
  }

  // ---- downloads and the case picker -----------------------------------------------------------
  function download(name, text, type) {
    const a = document.createElement("a");
    a.href = URL.createObjectURL(new Blob([text], { type }));
    a.download = name;
    document.body.append(a);
    a.click();
    a.remove();
  }

  // The picker says when the case on show is the pasted one.
  function markPasted() {
    const select = $("case-select");
    let o = select.querySelector('option[value=""]');
    if (!o) {
      o = document.createElement("option");
      o.value = "";
      o.textContent = "(the pasted case)";
      select.prepend(o);
    }
    select.value = "";
  }

  // The vehicle picker: the case list holds the chosen vehicle's cases.
  function fillCases(vehicle) {
    const select = $("case-select");
    select.replaceChildren();
    for (const c of state.cases.filter((c) => c.vehicle === vehicle)) {
      const o = document.createElement("option");
      o.value = c.name;
      o.textContent = c.name;
      o.title = c.description;
      select.append(o);
    }
    $("vehicle-select").value = vehicle;
    if (state.caseName !== null) select.value = state.caseName;
  }

  function wire() {
    $("vehicle-select").addEventListener("change", () => {
      const vehicle = $("vehicle-select").value;
      const first = state.cases.find((c) => c.vehicle === vehicle);
      if (!first) return;
      state.caseName = first.name;
      state.caseText = null;
      state.sets.clear();
      fillCases(vehicle);
      run();
    });
    $("download-case").addEventListener("click", () => {
      if (state.last) download(state.last.case_file_name, state.last.case_file, "application/json");
    });
    $("download-csv").addEventListener("click", () => {
      const resp = call(request("csv"));
      if (!resp.ok) return showError(resp);
      download(state.last.case_file_name.replace(/\.json$/, ".csv"), resp.csv, "text/csv");
    });
    $("copy-link").addEventListener("click", () => {
      if (navigator.clipboard) navigator.clipboard.writeText(location.href).catch(() => {});
    });
    $("case-select").addEventListener("change", () => {
      if ($("case-select").value === "") return;
      state.caseName = $("case-select").value;
      state.caseText = null;
      state.sets.clear();
      run();
    });
    const tryCase = (text) => {
      const before = [state.caseName, state.caseText, new Map(state.sets)];
      state.caseText = text;
      state.caseName = null;
      state.sets.clear();
      if (run()) markPasted();
      else [state.caseName, state.caseText, state.sets] = before;
    };
    $("run-pasted").addEventListener("click", () => tryCase($("case-text").value));
    $("case-upload").addEventListener("change", () => {
      const f = $("case-upload").files[0];
      if (f) f.text().then(tryCase, (e) => showError({ error: `error: ${f.name}: ${e}` }));
    });
  }

  async function main() {
    wire();
    readUrl();
    try {
      await startEngine();
    } catch (e) {
      showError({ error: `error: the engine did not start: ${e}` });
      return;
    }
    const cases = call({ op: "cases" });
    if (cases.ok === false) return showError(cases);
    state.cases = cases;
    for (const c of cases) {
      if ($("vehicle-select").querySelector(`option[value="${c.vehicle}"]`)) continue;
      const o = document.createElement("option");
      o.value = c.vehicle;
      o.textContent = c.vehicle_title;
      $("vehicle-select").append(o);
    }
    // The vehicle of the case the link names (a pasted case's is set by its run).
    const named = cases.find((c) => c.name === state.caseName);
    fillCases(named ? named.vehicle : cases[0].vehicle);
    if (state.caseText !== null) {
      $("case-text").value = state.caseText;
      markPasted();
    }
    run();
    document.body.dataset.ready = "1";
  }

  main().catch((e) => showError({ error: `error: ${e}` }));
})();
