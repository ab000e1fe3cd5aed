// web.keys: a student's keys and mouse in a chapter's page (headless Chromium, ctest/web/cdp.js):
//   Right and Left walk the scenes (the address follows: scene=...), L says the browser has no twin
//   and the window goes on (Right still works after it: natively, L then Right once killed the
//   window), a left-drag orbits a 3D scene's camera (its yaw and pitch change in the address).
//   F12 downloads the picture (into DOWNLOADS, when given).
//   node --experimental-websocket ctest/web/keys.js http://127.0.0.1:PORT/ [DOWNLOADS]
// Prints "ok: ..." per step; exits 1 with "FAIL: ..." at the first that does not hold.
"use strict";
const fs = require("fs");
const cdp = require("./cdp.js");
const [base, downloads] = process.argv.slice(2);

function fail(why) {
  console.log("FAIL: " + why);
  process.exit(1);
}
const address = "document.getElementById('canvas').dataset.address || ''";

async function main() {
  const page = await cdp.open();
  try {
    await page.visit(base + "lighting.html?scene=spot", address + " === 'scene=spot'");
    const steps = [["ArrowRight", "scene=coloured_lights"], ["ArrowLeft", "scene=spot"], ["L", null],
                   ["ArrowRight", "scene=coloured_lights"]];
    for (const [key, want] of steps) {
      await page.key(key);
      if (want) {
        await page.until(address + " === '" + want + "'", 10000).catch(() => null);
        const got = await page.evaluate(address);
        if (got !== want) fail(key + ": the address is ?" + got + ", expected ?" + want);
        console.log("ok: " + key + " -> ?" + got);
      } else {
        await cdp.sleep(300);  // a few frames with the twin asked for: the loop must survive them
        console.log("ok: " + key + " (no twin in a browser: the panel says so)");
      }
    }
    // F12: the picture downloads as a PNG (test_web.py then checks its lab:* metadata and
    // compares it with the reference, as labgrade grades any screenshot).
    if (downloads) {
      await page.allowDownloads(downloads);
      await page.visit(base + "lighting.html?scene=spot", address + " === 'scene=spot'");
      await page.key("F12");
      const t0 = Date.now();
      const done = () => fs.readdirSync(downloads).filter((f) => f.endsWith(".png"));
      while (!done().length && Date.now() - t0 < 10000) await cdp.sleep(100);
      if (!done().length) fail("F12 downloaded nothing into " + downloads);
      console.log("ok: F12 -> " + done()[0]);
    }
    // A left-drag across a 3D scene orbits its camera: yaw and pitch leave their defaults.
    await page.visit(base + "viewing.html?scene=perspective", address + " === 'scene=perspective'");
    await page.drag(900, 400, 1000, 360);
    await page.until(address + ".includes('yaw')", 10000).catch(() => null);
    const dragged = await page.evaluate(address);
    if (!/set=yaw%3D/.test(dragged) || !/set=pitch%3D/.test(dragged)) fail("a drag left the address at ?" + dragged);
    console.log("ok: drag -> ?" + dragged);
    const complaints = page.console.filter((l) => /error|Uncaught|abort/i.test(l));
    if (complaints.length) fail("the console says " + JSON.stringify(complaints.slice(0, 3)));
  } finally {
    await page.close();
  }
}

main().then(() => process.exit(0), (e) => fail(e.message));
