#!/usr/bin/env python3
"""gallery.py BUILD_DIR OUT_DIR [--pictures 'DIR/{chapter}']: renders every scene of every chapter
headless (or takes the pictures already rendered into that folder, {chapter} standing for each
chapter's name: CI's own renders) and writes
OUT_DIR/gallery.html with the pictures beside it (OUT_DIR/<chapter>/<scene>.png): per chapter and
scene the thumbnail (click: full size), the course section, the description, the parameters with
their defaults, the command line that renders it, and its fixed-function code (--print-gl) folded
under the picture. Self-contained: no network, no script from elsewhere."""
import html
import os
import re
import shutil
import subprocess
import sys

CHAPTERS = ["primitives", "transforms", "viewing", "lighting", "blending", "fog", "textures", "quadrics", "bezier"]


def run(args):
    return subprocess.run(args, capture_output=True, text=True, check=True).stdout


def main():
    args = sys.argv[1:]
    pictures = None
    if len(args) == 4 and args[2] == "--pictures":
        pictures = args[3]
        args = args[:2]
    if len(args) != 2:
        print("usage: gallery.py BUILD_DIR OUT_DIR [--pictures 'DIR/{chapter}']", file=sys.stderr)
        return 2
    build, out = args[0], os.path.abspath(args[1])
    os.makedirs(out, exist_ok=True)
    chapters = [c for c in CHAPTERS if os.access(os.path.join(build, "bin", c), os.X_OK)]
    if not chapters:
        print(f"gallery.py: no chapter executables in {build}/bin (build first)", file=sys.stderr)
        return 2
    sections, count = [], 0
    for ch in chapters:
        exe = os.path.join(build, "bin", ch)
        folder = os.path.join(out, ch)
        os.makedirs(folder, exist_ok=True)
        print(f"gallery: {ch} ...", file=sys.stderr, flush=True)
        if pictures:  # renders made already: copied, not redone
            made = pictures.replace("{chapter}", ch)
            for name in os.listdir(made):
                if name.endswith(".png"):
                    shutil.copyfile(os.path.join(made, name), os.path.join(folder, name))
        else:
            run([exe, "--headless", "--scene", "all", "--screenshot", folder + "/"])
        scenes = [line.split(None, 2) for line in run([exe, "--list-scenes"]).splitlines() if line.strip()]
        params = {}
        current = None
        for line in run([exe, "--scene", "all", "--list-params"]).splitlines():
            if not line.startswith(" ") and "(" in line:
                current = line.split(" ", 1)[0]
                params[current] = []
            elif current and line.strip() and not line.strip().startswith(("key ", "left-drag", "right-drag", "(no parameters)")):
                parts = line.split(None, 2)
                params[current].append((parts[0], parts[1] if len(parts) > 1 else ""))
        # Every scene's code from one process: each begins with its own "/* CHAPTER --scene NAME (" line.
        codes, current = {}, None
        for line in run([exe, "--scene", "all", "--print-gl"]).splitlines(keepends=True):
            m = re.match(r"/\* " + re.escape(ch) + r" --scene (\S+) \(", line)
            if m:
                current = m.group(1)
                codes[current] = ""
            if current:
                codes[current] += line
        cards = []
        for name, section, desc in scenes:
            code = codes.get(name, "")
            rows = "".join(f"<tr><td>{html.escape(k)}</td><td>{html.escape(v)}</td></tr>" for k, v in params.get(name, []))
            img = f"{ch}/{name}.png"
            cmd = f"build/bin/{ch} --headless --scene {name} --screenshot {name}.png"
            cards.append(f"""<div class="card"><a href="{img}"><img src="{img}" alt="{html.escape(ch)} {html.escape(name)}"></a>
<h3>{html.escape(name)} <span class="sec">{html.escape(section)}</span></h3><p>{html.escape(desc)}</p>
<code class="cmd">{html.escape(cmd)}</code>
<details><summary>parameters ({len(params.get(name, []))})</summary><table>{rows}</table></details>
<details><summary>fixed-function code (--print-gl)</summary><pre>{html.escape(code)}</pre></details></div>""")
            count += 1
        sections.append(f'<h2 id="{ch}">{ch}</h2><div class="grid">{"".join(cards)}</div>')
    nav = " · ".join(f'<a href="#{c}">{c}</a>' for c in chapters)
    page = f"""<!DOCTYPE html><html lang="en"><head><meta charset="utf-8"><title>Course lab suite: every scene</title>
<style>body{{font-family:sans-serif;margin:20px;background:#fafafa}} .grid{{display:flex;flex-wrap:wrap;gap:14px}}
.card{{background:#fff;border:1px solid #ddd;border-radius:6px;padding:10px;width:340px}} .card img{{width:340px;border:1px solid #eee}}
h3{{margin:6px 0 2px}} .sec{{color:#888;font-weight:normal}} .cmd{{display:block;font-size:11px;background:#f3f3f3;padding:4px;word-break:break-all}}
pre{{max-height:300px;overflow:auto;font-size:11px;background:#f7f7f7}} table{{font-size:12px}} td{{padding:0 6px}}</style></head>
<body><h1>Every scene of the course lab suite</h1><p>{count} scenes in {len(chapters)} chapters: {nav}. Click a picture for full size.</p>
{"".join(sections)}
<script>
window.addEventListener('load', function () {{
  var bad = 0, imgs = document.images;
  for (var i = 0; i < imgs.length; ++i)
    if (!imgs[i].complete || imgs[i].naturalWidth === 0) {{ bad++; console.error('image failed to load: ' + imgs[i].src); }}
  document.title = bad ? ('gallery: ' + bad + ' images failed') : ('gallery: ' + imgs.length + ' images');
  if (!bad) console.info('gallery: ' + imgs.length + ' images loaded');  // the test looks for this line
}});
</script></body></html>
"""
    path = os.path.join(out, "gallery.html")
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        f.write(page)
    os.replace(tmp, path)
    print(f"gallery: {count} scenes -> {path}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
