// The episode viewer's script: reads the page's data document, draws with plotly.js.
// Written for eos_bridge.view; the numbers (joints, triangle angles) come computed.
"use strict";
(async function () {
  performance.mark("eos:script");                   // plotly.js parsed and run
  const el = (id) => document.getElementById(id);
  const raw = el("eos-data");
  const bytes = Uint8Array.from(atob(raw.textContent.trim()), (c) => c.charCodeAt(0));
  const stream = new Blob([bytes]).stream().pipeThrough(new DecompressionStream("gzip"));
  const D = JSON.parse(await new Response(stream).text());
  const F = D.frames, T = D.tables;
  performance.mark("eos:data");
  const n = F.cycle.length;
  const fmt = (v, d) => (v === null || v === undefined) ? "\u2013" : Number(v).toFixed(d);
  let index = 0, playing = null, drawing = false, pending = null;

  const slider = el("cycle"), go = el("goto");
  slider.min = F.cycle[0]; slider.max = F.cycle[n - 1]; slider.value = F.cycle[0];
  go.min = F.cycle[0]; go.max = F.cycle[n - 1];

  // the frame shown for a cycle: the last kept at or before it
  function frameOf(cycle) {
    let lo = 0, hi = n - 1;
    if (cycle <= F.cycle[0]) return 0;
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if (F.cycle[mid] <= cycle) lo = mid; else hi = mid - 1;
    }
    return lo;
  }

  // ---- the scene ---------------------------------------------------------
  function surface(obj) {
    const xs = [], ys = [], zs = [];
    const nu = 28, nv = obj.kind === "sphere" ? 14 : 2;
    for (let i = 0; i <= nu; i++) {
      const u = 2 * Math.PI * i / nu, rx = [], ry = [], rz = [];
      for (let j = 0; j <= nv; j++) {
        let p;
        if (obj.kind === "sphere") {
          const v = Math.PI * j / nv;
          p = [obj.c[0] + obj.r * Math.cos(u) * Math.sin(v), obj.c[1] + obj.r * Math.sin(u) * Math.sin(v),
               obj.c[2] + obj.r * Math.cos(v)];
        } else {
          const t = obj.lo + (obj.hi - obj.lo) * j / nv, o = [0, 1, 2].filter((k) => k !== obj.axis);
          p = [0, 0, 0];
          p[obj.axis] = t;
          p[o[0]] = obj.c[o[0]] + obj.r * Math.cos(u);
          p[o[1]] = obj.c[o[1]] + obj.r * Math.sin(u);
        }
        rx.push(p[0]); ry.push(p[1]); rz.push(p[2]);
      }
      xs.push(rx); ys.push(ry); zs.push(rz);
    }
    return { x: xs, y: ys, z: zs };
  }

  // one grid per distinct object: the same arrays each frame, which plotly need not redraw
  const grids = new Map();
  function grid(o) {
    const key = JSON.stringify(o);
    if (!grids.has(key)) grids.set(key, surface(o));
    const g = grids.get(key);
    return { x: g.x, y: g.y, z: g.z };
  }

  const fingerColours = ["#2ca02c", "#9467bd", "#d62728"];
  function handTraces(i) {
    const out = [];
    const w = F.wrist[i], r = D.wrist_radius;
    const sq = [[-r, -r], [r, -r], [r, r], [-r, r], [-r, -r]];
    out.push({ type: "scatter3d", mode: "lines", name: "wrist", x: sq.map(() => w[0]),
               y: sq.map((s) => w[1] + s[0]), z: sq.map((s) => w[2] + s[1]),
               line: { color: "#555", width: 5 }, hoverinfo: "name" });
    F.pose[i].forEach((row, k) => {
      const j = T.pose[row];
      out.push({ type: "scatter3d", mode: "lines+markers", name: "finger " + (k + 1),
                 x: j.map((p) => p[0]), y: j.map((p) => p[1]), z: j.map((p) => p[2]),
                 line: { color: fingerColours[k], width: 7 }, marker: { size: 3, color: fingerColours[k] } });
    });
    T.objects[F.objects[i]].forEach((o, k) => {
      const s = grid(o);
      out.push(Object.assign(s, { type: "surface", name: "object " + (k + 1) + " (" + o.kind + ")",
        showscale: false, opacity: 0.45, colorscale: [[0, "#4c8bd6"], [1, "#4c8bd6"]],
        showlegend: true, hoverinfo: "name" }));
    });
    T.estimated[F.estimated[i]].forEach((o, k) => {
      const s = grid(o);
      out.push(Object.assign(s, { type: "surface", name: "estimated " + o.kind + " (conf " + fmt(o.conf, 2) + ")",
        showscale: false, opacity: 0.22, colorscale: [[0, "#e6a000"], [1, "#e6a000"]],
        showlegend: true, hoverinfo: "name" }));
    });
    const cs = T.contacts[F.contacts[i]];
    out.push({ type: "scatter3d", mode: "markers", name: "contacts (" + cs.length + ")",
               x: cs.map((c) => c[2]), y: cs.map((c) => c[3]), z: cs.map((c) => c[4]),
               text: cs.map((c) => "finger " + c[0] + ", link " + c[1]), hoverinfo: "text",
               marker: { size: 5, color: "#111", symbol: "diamond" } });
    const tri = F.triangle[i];
    if (tri) {
      const tips = F.pose[i].map((row) => T.pose[row][3]);
      const loop = [0, 1, 2, 0];
      out.push({ type: "scatter3d", mode: "lines", name: "grasp triangle " + tri.map((a) => fmt(a, 0) + "\u00b0").join(" "),
                 x: loop.map((k) => tips[k][0]), y: loop.map((k) => tips[k][1]), z: loop.map((k) => tips[k][2]),
                 line: { color: "#ff7f0e", width: 4, dash: "dash" } });
    }
    return out;
  }

  const sceneLayout = {
    margin: { l: 0, r: 0, t: 0, b: 0 }, uirevision: "keep", showlegend: true,
    legend: { x: 0, y: 1, font: { size: 11 }, bgcolor: "rgba(255,255,255,0.7)" },
    scene: { uirevision: "keep", aspectmode: "cube",
             xaxis: { title: { text: "x" }, range: D.range[0], nticks: 4 },
             yaxis: { title: { text: "y" }, range: D.range[1], nticks: 4 },
             zaxis: { title: { text: "z" }, range: D.range[2], nticks: 4 },
             camera: { eye: { x: -1.25, y: -1.05, z: 0.55 } } },
  };

  function jawTraces(i) {
    const out = [];
    const face = D.face, pins = T.pins[F.disc[i]] || [], angle = F.angle[i];
    out.push({ type: "scatter", mode: "lines", name: "face", fill: "toself", fillcolor: "rgba(120,120,120,0.25)",
               x: face.map((p) => p[0]), y: face.map((p) => p[1]), line: { color: "#222", width: 2 } });
    const rim = [];
    for (let k = 0; k <= 72; k++) rim.push([D.radius * Math.cos(k * Math.PI / 36), D.radius * Math.sin(k * Math.PI / 36)]);
    out.push({ type: "scatter", mode: "lines", name: "disc " + (D.agents[F.agent[i]] || ""),
               x: rim.map((p) => p[0]), y: rim.map((p) => p[1]), line: { color: "#888", dash: "dash" } });
    const contact = T.contacts[F.contacts[i]];
    const kinds = pins.map((p, k) => contact.edge.includes(k) ? "edge" : (contact.face.includes(k) ? "face" : "none"));
    const colours = { edge: "#d62728", face: "#2ca02c", none: "#ffffff" };
    const pts = pins.map((p) => { const a = (p[0] + angle) * Math.PI / 180; return [p[1] * Math.cos(a), p[1] * Math.sin(a)]; });
    out.push({ type: "scatter", mode: "markers", name: "pins (red: edge, green: face)",
               x: pts.map((p) => p[0]), y: pts.map((p) => p[1]),
               text: kinds.map((k, j) => "pin " + (j + 1) + ": " + k), hoverinfo: "text",
               marker: { size: 14, color: kinds.map((k) => colours[k]), line: { color: "#000", width: 1.5 } } });
    return out;
  }

  const jawLayout = {
    margin: { l: 40, r: 10, t: 10, b: 40 }, uirevision: "keep", showlegend: true,
    legend: { x: 0, y: 1, font: { size: 11 } },
    xaxis: { range: D.range, title: { text: "x" } },
    yaxis: { range: D.range, scaleanchor: "x", title: { text: "y" } },
  };

  // ---- the execution profile (thesis Figure 26's form) ---------------------
  const P = D.profile, rows = D.agents.length;
  // past 5000 marks (_page.py's GL_PROFILE, which then inlines the full bundle) WebGL draws them
  const marks = { type: P.cycle.length > 5000 ? "scattergl" : "scatter", mode: "markers", name: "executed",
                  x: P.cycle, y: P.row, hovertemplate: "cycle %{x}<extra>%{text}</extra>",
                  text: P.row.map((r) => D.agents[r] || "none"),
                  marker: { symbol: "line-ns-open", size: 11, line: { width: 1.4, color: "#000" }, color: "#000" } };
  const shapes = [{ type: "line", xref: "x", yref: "paper", x0: F.cycle[0], x1: F.cycle[0], y0: 0, y1: 1,
                    line: { color: "#1f77b4", width: 2 } }];
  const notes = [];
  if (P.boundary !== null && P.boundary !== undefined) {
    shapes.push({ type: "line", xref: "x", yref: "paper", x0: P.boundary, x1: P.boundary, y0: 0, y1: 1,
                  line: { color: "#d62728", width: 1 } });
    notes.push({ x: P.boundary, y: 1, yref: "paper", xanchor: "right", text: D.stages[0] + " ", showarrow: false,
                 font: { color: "#d62728", size: 11 } });
    notes.push({ x: P.boundary, y: 1, yref: "paper", xanchor: "left", text: " " + (D.stages[1] || ""), showarrow: false,
                 font: { color: "#d62728", size: 11 } });
  }
  const profileLayout = {
    margin: { l: 90, r: 10, t: 26, b: 40 }, showlegend: false, hovermode: "closest", shapes, annotations: notes,
    title: { text: D.kind === "jaw" ? "Disc execution profile" : "Agent execution profile", font: { size: 13 } },
    xaxis: { title: { text: "Cycle Number" }, range: [P.cycle[0] - 2, P.cycle[P.cycle.length - 1] + 2] },
    yaxis: { tickvals: D.agents.map((_, k) => k), ticktext: D.agents, range: [-0.7, rows - 0.3], fixedrange: true },
  };

  // ---- the side panel -----------------------------------------------------
  function ratingsTable(i) {
    const rated = T.ratings[F.ratings[i]];          // [[agent, rating], ...], list order
    const subs = F.subratings && F.subratings[i] >= 0 ? T.subratings[F.subratings[i]] : null;
    const winner = F.agent[i];
    const seen = new Set(rated.map((p) => p[0]));
    const order = rated.map((p, k) => [p, k]).sort((a, b) => (b[0][1] - a[0][1]) || (a[1] - b[1])).map((x) => x[0]);
    const w = D.weights;
    const jaw = D.kind === "jaw";                   // the jaw's trace has no sub-ratings
    let h = "<table><thead><tr><th>" + (jaw ? "disc" : "agent") + "</th>" +
            (jaw ? "" : "<th>default</th><th>opportunistic</th>") +
            (w && !jaw && w.length === 2 ? "<th>rating (" + w.map((v) => fmt(v, 2)).join("\u00b7D + ") + "\u00b7O)</th>" :
             w && !jaw ? "<th>rating (Equation 24; the learned sub-rating not shown)</th>" : "<th>rating</th>") +
            "</tr></thead><tbody>";
    const row = (a, cls, rating) => {
      const s = subs ? subs[a] : null;
      return "<tr class='" + cls + "' data-agent='" + D.agents[a] + "'><td>" + (cls === "winner" ? "\u2605 " : "") + D.agents[a] +
             "</td>" + (jaw ? "" : "<td>" + fmt(s && s[0], 4) + "</td><td>" + fmt(s && s[1], 4) + "</td>") +
             "<td>" + rating + "</td></tr>";
    };
    order.forEach((p) => { h += row(p[0], p[0] === winner ? "winner" : "rated", fmt(p[1], 4)); });
    const failed = D.agents.map((_, k) => k).filter((k) => !seen.has(k) && (subs ? subs[k] !== null : true));
    if (failed.length) {
      h += "<tr><td class='sep' colspan='" + (jaw ? 2 : 4) + "'>pre-condition failed (not rated)</td></tr>";
      failed.forEach((k) => { h += row(k, "failed", "\u2013"); });
    }
    h += "</tbody></table>";
    if (D.sub_note) h += "<p class='key'>" + D.sub_note + "</p>";
    else if (!subs && D.kind === "hand") h += "<p class='key'>This trace has no sub-ratings: make it with " +
        "<code>eos run --trace FILE --view PAGE</code> (or <code>run_episode(detail=True)</code>).</p>";
    return h;
  }

  function drawSide(i) {
    el("cycle-label").textContent = F.cycle[i] + " of " + D.profile.cycle[D.profile.cycle.length - 1];
    el("stage").textContent = D.kind === "jaw" ? F.action[i] : D.stages[F.stage[i]];
    el("agent").textContent = D.agents[F.agent[i]] || "none";
    el("changes").textContent = F.changes[i] === null || F.changes[i] === undefined ? "\u2013" :
        String(F.changes[i]) + (D.kind === "jaw" ? "" : " (values the body changed, besides its own opportunistic sub-rating)");
    el("changed").textContent = (F.changed[i] || []).join(", ") || "\u2013";
    if (D.kind === "jaw") {
      el("extra-key").textContent = "rotary angle";
      el("extra").textContent = fmt(F.angle[i], 1) + "\u00b0, " + F.summary[i];
    } else {
      const tri = F.triangle[i];
      el("extra-key").textContent = "grasp triangle";
      el("extra").textContent = tri ? tri.map((a) => fmt(a, 1) + "\u00b0").join(", ") : "\u2013";
    }
    el("ratings").innerHTML = ratingsTable(i);
  }

  async function draw(i) {
    index = i;
    slider.value = F.cycle[i];
    go.value = F.cycle[i];
    drawSide(i);
    if (drawing) { pending = i; return; }
    drawing = true;
    try {
      if (D.kind === "jaw") await Plotly.react("scene-plot", jawTraces(i), jawLayout, { responsive: false });
      else await Plotly.react("scene-plot", handTraces(i), sceneLayout, { responsive: false });
      await Plotly.relayout("profile", { "shapes[0].x0": F.cycle[i], "shapes[0].x1": F.cycle[i] });
    } finally {
      drawing = false;
    }
    if (pending !== null) { const p = pending; pending = null; await draw(p); }
  }

  function step(k) { draw(Math.max(0, Math.min(n - 1, index + k))); }
  function toggle() {
    if (playing) { clearInterval(playing); playing = null; el("play").textContent = "play"; return; }
    if (index >= n - 1) draw(0);
    el("play").textContent = "pause";
    playing = setInterval(() => {
      if (drawing) return;
      if (index >= n - 1) { toggle(); return; }
      step(1);
    }, 60);
  }

  await Plotly.newPlot("profile", [marks], profileLayout, { displaylogo: false, responsive: false });
  performance.mark("eos:profile");
  el("profile").on("plotly_click", (ev) => {
    if (ev && ev.points && ev.points.length) draw(frameOf(ev.points[0].x));
  });
  slider.addEventListener("input", () => draw(frameOf(Number(slider.value))));
  go.addEventListener("change", () => draw(frameOf(Number(go.value))));
  el("prev").addEventListener("click", () => step(-1));
  el("next").addEventListener("click", () => step(1));
  el("first").addEventListener("click", () => draw(0));
  el("last").addEventListener("click", () => draw(n - 1));
  el("play").addEventListener("click", toggle);
  document.addEventListener("keydown", (ev) => {
    if (ev.target === go) return;
    if (ev.key === "ArrowRight" || ev.key === "ArrowLeft") {
      ev.preventDefault();                          // the slider's own step too: one step a key
      step(ev.key === "ArrowRight" ? 1 : -1);
    } else if (ev.key === "Home") { ev.preventDefault(); draw(0); }
    else if (ev.key === "End") { ev.preventDefault(); draw(n - 1); }
    else if (ev.key === " " && ev.target.tagName !== "BUTTON") { ev.preventDefault(); toggle(); }
  });
  if (D.kind === "jaw") {                            // no IB counts in the jaw's trace
    el("stage-key").textContent = "action"; el("agent-key").textContent = "disc";
    el("changes").previousElementSibling.hidden = true; el("changes").hidden = true;
  }
  await draw(0);
  performance.mark("eos:ready");
  document.body.dataset.readyMs = String(Math.round(performance.now()));  // since navigation
  document.body.dataset.ready = "true";
})().catch((err) => { console.error("viewer: " + (err && err.stack || err)); });
