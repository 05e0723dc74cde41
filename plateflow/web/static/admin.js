/* The admin view: accounts, their API tokens (shown once) and the self-approval setting.
 * Every value is put on the page as text. */
"use strict";

async function call(method, path, body) {
  const response = await fetch(path, { method, headers: { "content-type": "application/json" },
    body: body === undefined ? undefined : JSON.stringify(body) });
  const data = await response.json().catch(() => ({}));
  if (!response.ok) throw new Error((data.error && data.error.message) || `${response.status}`);
  return data;
}

function say(text) { document.getElementById("admin-status").textContent = text; }

function cell(text) {
  const td = document.createElement("td");
  td.textContent = String(text ?? "");
  return td;
}

async function loadUsers() {
  const data = await call("GET", "/api/admin/users");
  const body = document.querySelector("#users-table tbody");
  body.replaceChildren();
  for (const user of data.users) {
    const row = document.createElement("tr");
    row.dataset.user = user.name;
    row.append(cell(user.name), cell(user.role), cell(user.tokens), cell(user.created_at), cell(user.created_by));
    const actions = document.createElement("td");
    const button = document.createElement("button");
    button.type = "button";
    button.textContent = "New API token";
    button.setAttribute("aria-label", `New API token for ${user.name}`);
    button.addEventListener("click", async () => {
      try {
        const made = await call("POST", `/api/admin/users/${encodeURIComponent(user.name)}/token`, { label: "made on the admin page" });
        document.getElementById("token-once").textContent = `API token of ${made.name} (shown only now): ${made.token}`;
        await loadUsers();
      } catch (err) { say(err.message); }
    });
    actions.append(button);
    row.append(actions);
    body.append(row);
  }
}

async function loadSettings() {
  const data = await call("GET", "/api/admin/settings");
  document.getElementById("self-approval").checked = data.self_approval;
}

document.getElementById("add-user").addEventListener("submit", async (event) => {
  event.preventDefault();
  const name = document.getElementById("new-name").value.trim();
  try {
    await call("POST", "/api/admin/users", { name, role: document.getElementById("new-role").value,
      password: document.getElementById("new-password").value });
    document.getElementById("new-password").value = "";
    say(`account ${name} added`);
    await loadUsers();
  } catch (err) { say(err.message); }
});

document.getElementById("self-approval").addEventListener("change", async (event) => {
  try {
    const data = await call("POST", "/api/admin/settings", { self_approval: event.target.checked });
    say(data.self_approval ? "self-approval allowed" : "self-approval not allowed");
  } catch (err) { say(err.message); event.target.checked = !event.target.checked; }
});

Promise.all([loadUsers(), loadSettings()])
  .catch((err) => say(err.message))
  .finally(() => { document.body.dataset.ready = "true"; });
