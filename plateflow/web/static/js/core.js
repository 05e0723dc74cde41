/* plateflow web app: Shared state and small helpers: el() (text only, never HTML), the API client,
 * the error panel, units.
 *
 * Plain JavaScript, no framework and no build step: plain scripts loaded in order (see
 * index.html), sharing one global scope. Every piece of user or server text is put on the
 * page with textContent (through el() below), never innerHTML, so a protocol containing
 * <script> is shown as text. */
"use strict";

const state = {
  options: null,
  size: 96,
  layouts: {},            // plate size -> layout view from the server
  role: "calibrant",
  drag: null,             // {anchor:[r,c], current:[r,c]} while the mouse is down on the grid
  job: null,              // id of the running translation
  seenEvents: 0,
  run: null,              // the run shown in the review: changes only when the user asks
  submitting: false,      // a Translate request is on its way (a double click starts one job)
  pinned: false,          // the user chose a review after Translate: the job's result must not replace it
  editedFrom: "",         // the run whose text and layout the editor holds, if any
  values: [],             // values the text leaves out, as `translate --set` settings
  undo: [], redo: [],     // layout views before / after each change of the plate
  cursor: [0, 0],         // the keyboard's well on the plate
  anchor: null,           // shift-selection start on the plate
  selection: [],          // wells selected by keyboard or header, waiting for Enter
  dragMode: "assign",     // what a drag over wells does: assign the role, or select
};
const JOB_KEY = "plateflow.job";
const DRAFT_KEY = "plateflow.draft";

/* ---------- small helpers ---------- */

function el(tag, props, ...children) {
  const node = document.createElement(tag);
  const p = props || {};
  if (p.class) node.className = p.class;
  if (p.text !== undefined && p.text !== null) node.textContent = String(p.text);
  if (p.title) node.title = p.title;
  for (const [k, v] of Object.entries(p.attrs || {})) node.setAttribute(k, v);
  for (const [k, v] of Object.entries(p.on || {})) node.addEventListener(k, v);
  for (const child of children.flat()) {
    if (child === null || child === undefined || child === false) continue;
    node.append(child instanceof Node ? child : document.createTextNode(String(child)));
  }
  return node;
}
const $ = (id) => document.getElementById(id);
// A translation is on its way from the click on Translate (the request not answered
// yet) to its last event; a review the user opens in that time stays on screen.
function jobPending() { return !!(state.submitting || state.job); }
function pinReview() { if (jobPending()) state.pinned = true; }

function clear(node) { while (node.firstChild) node.removeChild(node.firstChild); return node; }

class ApiError extends Error {
  constructor(kind, message) { super(message); this.kind = kind; }
}

async function api(method, path, body, raw) {
  const init = { method, headers: {} };
  if (body !== undefined) {
    init.headers["content-type"] = "application/json";
    init.body = JSON.stringify(body);
  }
  let response;
  try {
    response = await fetch(path, init);
  } catch (err) {
    throw new ApiError("ConnectionError", "the plateflow server cannot be reached: is `plateflow serve` still running?");
  }
  const type = response.headers.get("content-type") || "";
  if (!response.ok) {
    let kind = "HTTPError", message = `${response.status} ${response.statusText}`;
    if (type.includes("json")) {
      const data = await response.json();
      if (data && data.error) { kind = data.error.kind; message = data.error.message; }
    }
    throw new ApiError(kind, message);
  }
  return type.includes("json") && !raw ? response.json() : response;
}

function showError(err) {
  $("error-kind").textContent = (err && err.kind ? err.kind : "Error") + ":";
  $("error-message").textContent = err && err.message ? err.message : String(err);
  $("error-panel").hidden = false;
}
function clearError() { $("error-panel").hidden = true; }
function guard(fn) {
  return async (...args) => {
    try { clearError(); await fn(...args); } catch (err) { showError(err); }
  };
}

function duration(seconds) {
  if (seconds === null || seconds === undefined) return "–";
  const s = Math.round(seconds);
  const h = Math.floor(s / 3600), m = Math.floor((s % 3600) / 60), r = s % 60;
  if (h) return `${h} h ${m} min`;
  if (m) return `${m} min ${r ? r + " s" : ""}`.trim();
  return `${r} s`;
}
function volume(ul) {
  if (ul === null || ul === undefined) return "–";
  return ul >= 1000 ? `${(ul / 1000).toFixed(ul % 1000 ? 2 : 0)} mL` : `${+ul.toFixed(1)} µL`;
}

async function downloadFile(url, filename) {
  // Fetched rather than followed, so that a refusal shows in the error panel, not as a file.
  const response = await api("GET", url, undefined, true);
  saveBlob(await response.blob(), filename);
}

function saveBlob(blob, filename) {
  const url = URL.createObjectURL(blob);
  const link = el("a", { attrs: { href: url, download: filename } });
  document.body.append(link);
  link.click();
  link.remove();
  setTimeout(() => URL.revokeObjectURL(url), 1000);
}
