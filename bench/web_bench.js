// The web edition's speed in headless Chromium (SwiftShader, no GPU), for README's table:
//   node --experimental-websocket bench/web_bench.js [http://127.0.0.1:PORT/]   (a server of dist/web/)
// bench/web_bench.sh starts the server and runs this. It drives one Chromium through the DevTools
// protocol (ctest/web/cdp.js; no virtual time: real clocks) and prints, per chapter page, the time from the start
// of loading to the window's first frame, and for three scenes the frame time of 120 headless
// frames (`?scene=S&benchmark=120`, the native --benchmark's line).
"use strict";
const cdp = require("../ctest/web/cdp.js");
const base = process.argv[2] || "http://127.0.0.1:8000/";

async function main() {
  const page = await cdp.open();
  try {
    console.log("| chapter | page load to first frame (ms) |");
    console.log("|---|---|");
    for (const ch of ["primitives", "transforms", "viewing", "lighting", "blending", "fog", "textures", "quadrics", "bezier"]) {
      await page.visit(base + ch + ".html", "!!document.getElementById('canvas').dataset.firstFrameMs", 120000);
      console.log("| " + ch + " | " + (await page.evaluate("document.getElementById('canvas').dataset.firstFrameMs")) + " |");
    }
    console.log("");
    for (const [ch, scene] of [["lighting", "defaults"], ["lighting", "spot"], ["textures", "sphere"]]) {
      await page.visit(base + ch + ".html?scene=" + scene + "&benchmark=120", "document.title === 'ready'", 120000);
      const line = await page.evaluate("document.getElementById('output').textContent + ' ' + document.getElementById('error').textContent");
      console.log(ch + " " + line.trim());
    }
  } finally {
    await page.close();
  }
}

main().then(() => process.exit(0), (e) => { console.error("web_bench: " + e.message); process.exit(1); });
