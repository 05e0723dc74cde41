/* plateflow accounts in the page: the CSRF header, the signed-in bar, reject and revoke.
 *
 * Loaded before app.js on every page. On a shared server (accounts on) every
 * state-changing fetch carries the session's CSRF token (the pf_csrf cookie, which the
 * server checks against the session's own token), a 401 sends the browser to /login,
 * and the top bar names the account. On a single-user server it only wraps fetch. */
"use strict";

(() => {
  const UNSAFE = new Set(["POST", "PUT", "PATCH", "DELETE"]);
  const realFetch = window.fetch.bind(window);

  function cookie(name) {
    for (const part of document.cookie.split(";")) {
      const [key, ...rest] = part.trim().split("=");
      if (key === name) return decodeURIComponent(rest.join("="));
    }
    return "";
  }

  window.fetch = async (input, init) => {
    let options = init || {};
    const method = (options.method || (input instanceof Request ? input.method : "GET")).toUpperCase();
    const token = cookie("pf_csrf");
    if (UNSAFE.has(method) && token) {
      const headers = new Headers(options.headers || {});
      headers.set("X-CSRF-Token", token);
      options = { ...options, headers };
    }
    const response = await realFetch(input, options);
    if (response.status === 401 && !location.pathname.startsWith("/login")) {
      location.assign("/login");
    }
    return response;
  };

  function node(tag, attrs, text) {
    const n = document.createElement(tag);
    for (const [k, v] of Object.entries(attrs || {})) n.setAttribute(k, v);
    if (text !== undefined) n.textContent = text;
    return n;
  }

  async function send(method, path, body) {
    const response = await fetch(path, { method, headers: { "content-type": "application/json" },
      body: body === undefined ? undefined : JSON.stringify(body) });
    const data = await response.json().catch(() => ({}));
    if (!response.ok) throw new Error((data.error && data.error.message) || `${response.status}`);
    return data;
  }

  function currentRun() {
    // app.js keeps the reviewed run in its top-level `state` (a global binding of that script).
    return typeof state !== "undefined" && state ? state.run : null;  // eslint-disable-line no-undef
  }

  function showReview(run) {
    if (typeof state !== "undefined" && state) state.run = run;  // eslint-disable-line no-undef
    if (typeof renderReview === "function") renderReview(run);  // eslint-disable-line no-undef
  }

  function signoffControls(me) {
    const approval = document.getElementById("approval");
    if (!approval || !["reviewer", "admin"].includes(me.role)) return;
    const box = node("div", { class: "signoff", id: "signoff" });
    const reason = node("input", { type: "text", id: "signoff-reason", maxlength: "2000",
      placeholder: "reason (to reject or revoke)", "aria-label": "reason to reject or revoke" });
    const reject = node("button", { type: "button", id: "reject" }, "Reject run");
    const revoke = node("button", { type: "button", id: "revoke" }, "Revoke approval");
    const status = node("span", { class: "muted", id: "signoff-status", role: "status" });
    async function act(kind) {
      const run = currentRun();
      if (!run) { status.textContent = "open a run first"; return; }
      const text = reason.value.trim();
      if (!text) { status.textContent = `give a reason to ${kind}`; reason.focus(); return; }
      try {
        const updated = await send("POST", `/api/runs/${encodeURIComponent(run.run_id)}/${kind}`,
          { run_id: run.run_id, reason: text });
        reason.value = "";
        status.textContent = kind === "reject" ? "rejected: recorded with your reason" : "approval revoked";
        showReview(updated);
      } catch (err) {
        status.textContent = err.message;
      }
    }
    reject.addEventListener("click", () => act("reject"));
    revoke.addEventListener("click", () => act("revoke"));
    box.append(reason, reject, revoke, status);
    approval.after(box);
  }

  async function accountBar() {
    let me;
    try { me = await (await realFetch("/api/me")).json(); } catch (err) { return; }
    window.plateflowAccount = me;
    if (!me.accounts || !me.name) return;
    const bar = node("div", { class: "account", id: "account" });
    bar.append(node("span", { id: "account-name" }, `${me.name} · ${me.role}`));
    if (["reviewer", "admin"].includes(me.role)) bar.append(node("a", { href: "/audit", id: "audit-link" }, "Audit trail"));
    if (me.role === "admin") bar.append(node("a", { href: "/admin", id: "admin-link" }, "Accounts"));
    const out = node("button", { type: "button", class: "link", id: "sign-out" }, "Sign out");
    out.addEventListener("click", async () => {
      await fetch("/api/logout", { method: "POST" });
      location.assign("/login");
    });
    bar.append(out);
    const top = document.querySelector(".topbar") || document.body;
    top.append(bar);
    const approver = document.getElementById("approver");
    if (approver) {  // the signer is the signed-in account, never a typed name
      approver.value = me.name;
      approver.readOnly = true;
      approver.title = "you sign as the account you are signed in with";
    }
    signoffControls(me);
  }

  if (document.readyState === "loading") document.addEventListener("DOMContentLoaded", accountBar);
  else accountBar();
})();
