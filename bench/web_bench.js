// The web edition's speed in headless Chromium (SwiftShader, no GPU), for README's table:
//   node --experimental-websocket bench/web_bench.js [http://127.0.0.1:PORT/]   (a server of dist/web/)
// bench/web_bench.sh starts the server and runs this. It drives one Chromium through the DevTools
// protocol (no virtual time: real clocks) and prints, per chapter page, the time from the start
// of loading to the window's first frame, and for three scenes the frame time of 120 headless
// frames (`?scene=S&benchmark=120`, the native --benchmark's line).
"use strict";
const { spawn } = require("child_process");
const fs = require("fs");
const os = require("os");
const path = require("path");

const base = process.argv[2] || "http://127.0.0.1:8000/";
const chromium = ["chromium", "chromium-browser"].find((c) => fs.existsSync("/usr/bin/" + c));
const profile = fs.mkdtempSync(path.join(os.tmpdir(), "web-bench-"));
const browser = spawn("/usr/bin/" + chromium, ["--headless", "--no-sandbox", "--use-angle=swiftshader",
  "--enable-unsafe-swiftshader", "--window-size=1400,800", "--remote-debugging-port=0", "--user-data-dir=" + profile,
  "about:blank"], { stdio: ["ignore", "ignore", "pipe"] });

function devtoolsUrl() {
  return new Promise((resolve, reject) => {
    let text = "";
    browser.stderr.on("data", (d) => {
      text += d;
      const m = text.match(/DevTools listening on (ws:\/\/\S+)/);
      if (m) resolve(m[1]);
    });
    browser.on("exit", () => reject(new Error("chromium exited: " + text.slice(-500))));
  });
}

let ws, nextId = 1;
const waiting = new Map();
function send(method, params = {}, sessionId) {
  const id = nextId++;
  ws.send(JSON.stringify({ id, method, params, sessionId }));
  return new Promise((resolve, reject) => waiting.set(id, { resolve, reject }));
}
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

async function evaluate(session, expression) {
  const r = await send("Runtime.evaluate", { expression, returnByValue: true }, session);
  return r.result.value;
}

// Opens url and waits (real time) until `done` (a JS expression) is true; returns `what`'s value.
async function visit(session, url, done, what, limitMs = 120000) {
  await send("Page.navigate", { url }, session);
  const t0 = Date.now();
  for (;;) {
    await sleep(100);
    if (await evaluate(session, done)) return evaluate(session, what);
    if (Date.now() - t0 > limitMs) throw new Error("timed out: " + url);
  }
}

async function main() {
  ws = new WebSocket(await devtoolsUrl());
  await new Promise((r) => ws.addEventListener("open", r));
  ws.addEventListener("message", (e) => {
    const m = JSON.parse(e.data);
    if (m.id && waiting.has(m.id)) {
      const w = waiting.get(m.id);
      waiting.delete(m.id);
      m.error ? w.reject(new Error(m.error.message)) : w.resolve(m.result);
    }
  });
  const { targetId } = await send("Target.createTarget", { url: "about:blank" });
  const { sessionId } = await send("Target.attachToTarget", { targetId, flatten: true });
  await send("Page.enable", {}, sessionId);
  await send("Runtime.enable", {}, sessionId);
  console.log("| chapter | page load to first frame (ms) |");
  console.log("|---|---|");
  for (const ch of ["primitives", "transforms", "viewing", "lighting", "blending", "fog", "textures", "quadrics", "bezier"]) {
    const ms = await visit(sessionId, base + ch + ".html", "!!document.getElementById('canvas').dataset.firstFrameMs",
      "document.getElementById('canvas').dataset.firstFrameMs");
    console.log("| " + ch + " | " + ms + " |");
  }
  console.log("");
  for (const [ch, scene] of [["lighting", "defaults"], ["lighting", "spot"], ["textures", "sphere"]]) {
    const line = await visit(sessionId, base + ch + ".html?scene=" + scene + "&benchmark=120",
      "document.title === 'ready'", "document.getElementById('output').textContent + ' ' + document.getElementById('error').textContent");
    console.log(ch + " " + line.trim());
  }
}

// The profile goes once Chromium has exited (it writes there until then).
function end(status) {
  browser.on("exit", () => {
    fs.rmSync(profile, { recursive: true, force: true, maxRetries: 10, retryDelay: 200 });  // its helpers may linger
    process.exit(status);
  });
  browser.kill();
}
main().then(() => end(0), (e) => { console.error("web_bench: " + e.message); end(1); });
