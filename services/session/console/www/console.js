// ttr operator console: polls the JSON endpoints and renders the sessions list,
// one session's conversation, its latest scene (canvas) and grounding trace.
// Plain browser JavaScript, no libraries, no build step.
"use strict";

const POLL_MS = 2000;
const PALETTE = ["#e8590c", "#1c7ed6", "#ae3ec9", "#f59f00", "#0ca678", "#d6336c", "#5c7cfa"];
let selected = null;
let timer = null;

function $(id) { return document.getElementById(id); }

function el(tag, attrs, ...children) {
  const node = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs || {})) {
    if (k === "class") node.className = v; else node.setAttribute(k, v);
  }
  for (const c of children) node.append(c instanceof Node ? c : document.createTextNode(String(c)));
  return node;
}

function shortEnum(value, prefix) {
  return value ? String(value).replace(prefix, "").replace(/_/g, " ").toLowerCase() : "";
}
const sessionState = (s) => shortEnum(s, "SESSION_STATE_");
const ambiguity = (s) =>
  (s && s !== "AMBIGUITY_STATE_UNSPECIFIED" ? String(s).replace("AMBIGUITY_STATE_", "") : "");

function age(nowMs, thenMs) {
  const s = Math.max(0, Math.round((nowMs - Number(thenMs || nowMs)) / 1000));
  if (s < 60) return s + " s";
  if (s < 3600) return Math.floor(s / 60) + " min";
  return Math.floor(s / 3600) + " h";
}

async function getJson(url) {
  const response = await fetch(url, { credentials: "same-origin", cache: "no-store" });
  if (response.status === 401) { window.location = "/console/login"; throw new Error("log in"); }
  const body = await response.json();
  if (!response.ok) throw new Error(body.error || response.statusText);
  return body;
}

function setStatus(text, ok) {
  const status = $("status");
  status.textContent = text;
  status.className = "status " + (ok ? "ok" : "bad");
}

function renderSessions(data) {
  const tbody = $("sessions").querySelector("tbody");
  tbody.replaceChildren();
  const sessions = data.sessions || [];
  $("session-count").textContent = "(" + sessions.length + (data.truncated ? "+" : "") + ")";
  $("no-sessions").hidden = sessions.length > 0;
  for (const s of sessions) {
    const row = el("tr", { "data-robot": s.robot_id, class: s.robot_id === selected ? "selected" : "" },
      el("td", { class: "robot" }, s.robot_id),
      el("td", {}, el("span", { class: "badge " + (s.session_state || "") }, sessionState(s.session_state))),
      el("td", { class: "num" }, s.turn || "0"),
      el("td", { class: "num" }, age(data.now_unix_ms, s.updated_unix_ms)));
    row.addEventListener("click", () => select(s.robot_id));
    tbody.append(row);
  }
}

function captionOf(session, regionIndex) {
  const regions = (session.scene_regions && session.scene_regions.regions) || [];
  return regionIndex >= 0 && regionIndex < regions.length ? regions[regionIndex].caption || "" : "";
}

function sameBox(a, b) {
  return a && b && ["x", "y", "w", "h"].every((k) => Math.abs((a[k] || 0) - (b[k] || 0)) < 0.5);
}

// Draws the regions (thin, grey), the candidates (coloured, numbered) and the
// chosen object (thick, green) scaled into the canvas. Returns the boxes drawn.
function drawScene(session) {
  const canvas = $("scene");
  const ctx = canvas.getContext("2d");
  const regions = (session.scene_regions && session.scene_regions.regions) || [];
  const candidates = session.candidates || [];
  let width = (session.image_size && session.image_size.width) || 0;
  let height = (session.image_size && session.image_size.height) || 0;
  for (const r of regions) {  // No image size: fit the boxes.
    const b = r.box || {};
    width = Math.max(width, (b.x || 0) + (b.w || 0));
    height = Math.max(height, (b.y || 0) + (b.h || 0));
  }
  width = width || 640; height = height || 480;
  const cssWidth = canvas.parentElement.clientWidth - 2;
  const scale = cssWidth / width;
  const ratio = window.devicePixelRatio || 1;
  canvas.style.width = cssWidth + "px";
  canvas.style.height = Math.round(height * scale) + "px";
  canvas.width = Math.round(cssWidth * ratio);
  canvas.height = Math.round(height * scale * ratio);
  ctx.setTransform(ratio * scale, 0, 0, ratio * scale, 0, 0);

  const bg = ctx.createLinearGradient(0, 0, 0, height);
  bg.addColorStop(0, "#1f2937");
  bg.addColorStop(1, "#111827");
  ctx.fillStyle = bg;
  ctx.fillRect(0, 0, width, height);
  ctx.strokeStyle = "rgba(255,255,255,0.05)";
  ctx.lineWidth = 1 / scale;
  for (let x = 0; x < width; x += 40) { ctx.beginPath(); ctx.moveTo(x, 0); ctx.lineTo(x, height); ctx.stroke(); }
  for (let y = 0; y < height; y += 40) { ctx.beginPath(); ctx.moveTo(0, y); ctx.lineTo(width, y); ctx.stroke(); }

  const font = Math.max(11, 13 / scale);
  ctx.font = font + "px system-ui, sans-serif";
  ctx.textBaseline = "top";
  function label(text, x, y, color) {
    const pad = 3 / scale;
    const w = ctx.measureText(text).width + 2 * pad;
    const top = Math.max(0, y - font - 2 * pad);
    ctx.fillStyle = color;
    ctx.fillRect(x, top, w, font + 2 * pad);
    ctx.fillStyle = "#fff";
    ctx.fillText(text, x + pad, top + pad);
  }
  let drawn = 0;
  // Regions merged into a candidate get only their index (the candidate's label
  // and the trace name them); the others their caption too.
  const inCandidate = new Set();
  for (const c of candidates) for (const i of c.region_indices || []) inCandidate.add(i);
  ctx.setLineDash([6 / scale, 4 / scale]);
  regions.forEach((r, i) => {
    const b = r.box || {};
    ctx.strokeStyle = "rgba(203,213,225,0.65)";
    ctx.lineWidth = 1.5 / scale;
    ctx.strokeRect(b.x || 0, b.y || 0, b.w || 0, b.h || 0);
    ctx.fillStyle = "rgba(203,213,225,0.9)";
    if (inCandidate.has(i)) {
      ctx.fillText(String(i), (b.x || 0) + 4 / scale, (b.y || 0) + 4 / scale);
    } else {  // Bottom-left inside the box, clear of the candidates' labels above.
      ctx.fillText(i + ": " + (r.caption || ""), (b.x || 0) + 4 / scale,
                   (b.y || 0) + (b.h || 0) - font - 4 / scale);
    }
    drawn++;
  });
  ctx.setLineDash([]);
  candidates.forEach((c, i) => {
    const b = c.box || {};
    const color = PALETTE[i % PALETTE.length];
    ctx.fillStyle = color + "22";
    ctx.fillRect(b.x || 0, b.y || 0, b.w || 0, b.h || 0);
    ctx.strokeStyle = color;
    ctx.lineWidth = 3 / scale;
    ctx.strokeRect(b.x || 0, b.y || 0, b.w || 0, b.h || 0);
    label("#" + i + " " + (c.caption || ""), b.x || 0, b.y || 0, color);
    drawn++;
  });
  if (session.grounded_object && session.grounded_object.box) {
    const b = session.grounded_object.box;
    ctx.strokeStyle = "#40c057";
    ctx.lineWidth = 6 / scale;
    ctx.strokeRect((b.x || 0) - 4 / scale, (b.y || 0) - 4 / scale, (b.w || 0) + 8 / scale, (b.h || 0) + 8 / scale);
    label("chosen: " + (session.grounded_object.caption || ""), b.x || 0, (b.y || 0) + (b.h || 0) + 26 / scale, "#2f9e44");
    drawn++;
  }
  if (!regions.length && !candidates.length) {
    ctx.fillStyle = "#9ca3af";
    ctx.fillText("no scene yet", 20, 20);
  }
  canvas.dataset.drawn = String(drawn);
  return drawn;
}

function renderSession(data) {
  const s = data.session;
  $("placeholder").hidden = true;
  $("detail").hidden = false;
  $("detail-robot").textContent = s.robot_id;
  $("detail-state").textContent = sessionState(s.session_state);
  $("detail-state").className = "badge " + (s.session_state || "");
  $("detail-ambiguity").textContent = ambiguity(s.state);
  $("detail-ambiguity").hidden = !ambiguity(s.state);
  $("detail-instruction").textContent = s.instruction ? "\u201c" + s.instruction + "\u201d" : "";
  const pending = s.pending_question && s.pending_question.text;
  $("detail-pending").hidden = !pending;
  $("detail-pending").textContent = pending ? "Waiting for an answer to: " + pending : "";
  if (s.abort_reason) { $("detail-pending").hidden = false; $("detail-pending").textContent = "Aborted: " + s.abort_reason; }

  const chosen = s.grounded_object;
  const cands = $("candidates").querySelector("tbody");
  cands.replaceChildren();
  (s.candidates || []).forEach((c, i) => {
    const isChosen = chosen && sameBox(chosen.box, c.box) && chosen.caption === c.caption;
    cands.append(el("tr", { class: "candidate" + (isChosen ? " chosen" : "") },
      el("td", {}, el("i", { class: "sw", style: "background:" + PALETTE[i % PALETTE.length] }), i),
      el("td", {}, c.caption || "", isChosen ? el("span", { class: "badge SESSION_STATE_GROUNDED" }, "chosen") : ""),
      el("td", { class: "num" }, (c.score || 0).toFixed(3)),
      el("td", { class: "num" }, (c.region_indices || []).join(", "))));
  });

  const log = $("history");
  log.replaceChildren();
  for (const h of s.history || []) {
    const item = el("li", { class: "turn " + (h.kind || "") },
      el("div", { class: "turn-head" },
        el("span", { class: "turn-no" }, "turn " + (h.turn || 0)),
        el("span", { class: "kind" }, h.kind || ""),
        ambiguity(h.state) ? el("span", { class: "badge ambiguity" }, ambiguity(h.state)) : "",
        h.session_state ? el("span", { class: "badge " + h.session_state }, sessionState(h.session_state)) : ""));
    if (h.text) item.append(el("div", { class: "said person" }, el("b", {}, "person"), h.text));
    if (h.kind === "observe") item.append(el("div", { class: "said scene" }, el("b", {}, "robot"), "shows a scene"));
    if (h.response) item.append(el("div", { class: "said robot" }, el("b", {}, "robot"), h.response));
    log.append(item);
  }

  const trace = $("trace").querySelector("tbody");
  trace.replaceChildren();
  const fmt = (v) => (v === undefined ? "" : Number(v).toFixed(3));
  for (const t of s.grounding_trace || []) {
    const idx = t.region_index === undefined ? -1 : t.region_index;
    trace.append(el("tr", { class: "action-" + (t.action || "") },
      el("td", { class: "num" }, idx >= 0 ? idx : ""),
      el("td", {}, captionOf(s, idx)),
      el("td", {}, el("span", { class: "action" }, t.action || "")),
      el("td", { class: "num" }, t.into_candidate >= 0 ? "#" + t.into_candidate : ""),
      el("td", { class: "num" }, t.action === "state" ? "" : fmt(t.similarity)),
      el("td", { class: "num" }, t.iou ? fmt(t.iou) : ""),
      el("td", { class: "num" }, t.pair_similarity ? fmt(t.pair_similarity) : ""),
      el("td", { class: "note" }, t.note || "")));
  }
  drawScene(s);
  document.body.dataset.session = s.robot_id;
}

async function refresh() {
  try {
    const list = await getJson("/console/api/sessions");
    renderSessions(list);
    if (selected) {
      try {
        renderSession(await getJson("/console/api/session?robot=" + encodeURIComponent(selected)));
      } catch (e) {
        $("detail").hidden = true;
        $("placeholder").hidden = false;
        $("placeholder").querySelector("p").textContent = selected + ": " + e.message;
      }
    }
    setStatus("updated " + new Date().toLocaleTimeString(), true);
  } catch (e) {
    setStatus(e.message, false);
  }
}

function select(robot) {
  selected = robot;
  window.history.replaceState(null, "", "#robot=" + encodeURIComponent(robot));
  refresh();
}

function schedule() {
  clearInterval(timer);
  if ($("live").checked) timer = setInterval(refresh, POLL_MS);
}

const fromHash = /robot=([^&]+)/.exec(window.location.hash);
if (fromHash) selected = decodeURIComponent(fromHash[1]);
$("live").addEventListener("change", schedule);
window.addEventListener("resize", refresh);
refresh();
schedule();
