// Headless Chromium driven through the DevTools protocol, for what --dump-dom cannot do: real
// clocks (bench/web_bench.js) and a student's keys and mouse (ctest/web/keys.js). Node 20 with
// --experimental-websocket (its WebSocket client); nothing else.
//   const cdp = require("./cdp.js");
//   const page = await cdp.open();            // Chromium on SwiftShader, one tab
//   await page.visit(url, "document.title === 'ready'");
//   await page.key("ArrowRight"); await page.drag(x0, y0, x1, y1); await page.evaluate("...");
//   await page.allowDownloads(dir);           // F12's screenshot lands in dir
//   await page.close();
"use strict";
const { spawn } = require("child_process");
const fs = require("fs");
const os = require("os");
const path = require("path");

const sleep = (ms) => new Promise((r) => setTimeout(r, ms));
// DOM key names -> the codes the protocol wants for them (a few a student presses)
const KEYS = {
  ArrowRight: { code: "ArrowRight", keyCode: 39 }, ArrowLeft: { code: "ArrowLeft", keyCode: 37 },
  Tab: { code: "Tab", keyCode: 9 }, F12: { code: "F12", keyCode: 123 },
};

async function open({ width = 1400, height = 800 } = {}) {
  const exe = ["chromium", "chromium-browser"].map((c) => "/usr/bin/" + c).find((c) => fs.existsSync(c));
  if (!exe) throw new Error("chromium is not installed");
  const profile = fs.mkdtempSync(path.join(os.tmpdir(), "cdp-"));
  const browser = spawn(exe, ["--headless", "--no-sandbox", "--use-angle=swiftshader", "--enable-unsafe-swiftshader",
    "--window-size=" + width + "," + height, "--remote-debugging-port=0", "--user-data-dir=" + profile, "about:blank"],
  { stdio: ["ignore", "ignore", "pipe"] });
  const wsUrl = await new Promise((resolve, reject) => {
    let text = "";
    browser.stderr.on("data", (d) => {
      text += d;
      const m = text.match(/DevTools listening on (ws:\/\/\S+)/);
      if (m) resolve(m[1]);
    });
    browser.on("exit", () => reject(new Error("chromium exited: " + text.slice(-500))));
  });
  const ws = new WebSocket(wsUrl);
  await new Promise((r) => ws.addEventListener("open", r));
  let nextId = 1;
  const waiting = new Map();
  const console = [];
  ws.addEventListener("message", (e) => {
    const m = JSON.parse(e.data);
    if (m.id && waiting.has(m.id)) {
      const w = waiting.get(m.id);
      waiting.delete(m.id);
      m.error ? w.reject(new Error(m.error.message)) : w.resolve(m.result);
    } else if (m.method === "Runtime.consoleAPICalled") {
      console.push(m.params.args.map((a) => a.value).join(" "));
    }
  });
  let session;
  const sendTo = (sessionId, method, params = {}) => {
    const id = nextId++;
    ws.send(JSON.stringify({ id, method, params, sessionId }));
    return new Promise((resolve, reject) => waiting.set(id, { resolve, reject }));
  };
  const send = (method, params = {}) => sendTo(session, method, params);
  const { targetId } = await send("Target.createTarget", { url: "about:blank" });
  session = (await send("Target.attachToTarget", { targetId, flatten: true })).sessionId;
  await send("Page.enable");
  await send("Runtime.enable");

  const page = {
    console,
    async evaluate(expression) {
      const r = await send("Runtime.evaluate", { expression, returnByValue: true });
      return r.result.value;
    },
    // Until `condition` (a JS expression) holds, at most limitMs of real time.
    async until(condition, limitMs = 60000) {
      const t0 = Date.now();
      while (!(await page.evaluate(condition))) {
        if (Date.now() - t0 > limitMs) throw new Error("timed out waiting for " + condition);
        await sleep(50);
      }
    },
    async visit(url, condition, limitMs) {
      await send("Page.navigate", { url });
      await sleep(100);
      await page.until(condition, limitMs);
    },
    // What the page downloads (a screenshot, an export) is saved into dir, under its own name.
    async allowDownloads(dir) {
      await sendTo(undefined, "Browser.setDownloadBehavior", { behavior: "allow", downloadPath: dir });
    },
    async key(name) {
      const k = KEYS[name] || { code: "Key" + name.toUpperCase(), keyCode: name.toUpperCase().charCodeAt(0) };
      const common = { key: name.length === 1 ? name.toLowerCase() : name, code: k.code, windowsVirtualKeyCode: k.keyCode };
      await send("Input.dispatchKeyEvent", { type: "keyDown", ...common, text: name.length === 1 ? name.toLowerCase() : undefined });
      await send("Input.dispatchKeyEvent", { type: "keyUp", ...common });
    },
    async drag(x0, y0, x1, y1, steps = 10) {
      await send("Input.dispatchMouseEvent", { type: "mouseMoved", x: x0, y: y0 });
      await send("Input.dispatchMouseEvent", { type: "mousePressed", x: x0, y: y0, button: "left", buttons: 1, clickCount: 1 });
      for (let i = 1; i <= steps; ++i) {
        await send("Input.dispatchMouseEvent", { type: "mouseMoved", x: x0 + (x1 - x0) * i / steps,
          y: y0 + (y1 - y0) * i / steps, button: "left", buttons: 1 });
        await sleep(30);
      }
      await send("Input.dispatchMouseEvent", { type: "mouseReleased", x: x1, y: y1, button: "left", buttons: 0, clickCount: 1 });
    },
    // The profile goes once Chromium has exited (its helpers may write there until then).
    close() {
      return new Promise((resolve) => {
        browser.on("exit", () => {
          fs.rmSync(profile, { recursive: true, force: true, maxRetries: 10, retryDelay: 200 });
          resolve();
        });
        browser.kill();
      });
    },
  };
  return page;
}

module.exports = { open, sleep };
