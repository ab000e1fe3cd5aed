// Runs a chapter's WebAssembly program under Node with the given arguments, as the page does in
// a browser (its stdout and stderr as the program's, its exit status as ours):
//   node common/web/run-node.js build-web/bin/primitives.js --list-scenes
// scripts/package-web.sh lists each chapter's scenes for the index this way.
"use strict";
const fs = require("fs");
const path = require("path");
const [program, ...args] = process.argv.slice(2);
const file = path.resolve(program);
const Module = {
  // The .wasm handed over as bytes: Emscripten 3.1.6 would fetch() it, which Node 18+ has, but not
  // for a file's path.
  wasmBinary: fs.readFileSync(file.replace(/\.js$/, ".wasm")),
  print: (line) => process.stdout.write(line + "\n"),
  printErr: (line) => process.stderr.write(line + "\n"),
  onRuntimeInitialized: () => {
    const status = Module.callMain(args);
    process.exitCode = typeof status === "number" ? status : 0;
  },
};
// The program's script, given our Module (as a page's global one would be) and Node's require.
new Function("Module", "require", "__filename", "__dirname", fs.readFileSync(file, "utf8"))(
  Module, require, file, path.dirname(file));
