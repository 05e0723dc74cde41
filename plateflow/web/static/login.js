/* The sign-in form: POST /api/login (auth.js adds the CSRF header), then the app. */
"use strict";

document.getElementById("login-form").addEventListener("submit", async (event) => {
  event.preventDefault();
  const error = document.getElementById("login-error");
  const name = document.getElementById("login-name").value.trim();
  const password = document.getElementById("login-password").value;
  if (!name || !password) { error.textContent = "type your name and password"; return; }
  error.textContent = "";
  const response = await fetch("/api/login", { method: "POST",
    headers: { "content-type": "application/json" }, body: JSON.stringify({ name, password }) });
  if (response.ok) { location.assign("/"); return; }
  const data = await response.json().catch(() => ({}));
  error.textContent = (data.error && data.error.message) || `sign-in failed (${response.status})`;
});
document.body.dataset.ready = "true";
