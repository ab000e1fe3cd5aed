#!/usr/bin/env python3
"""index.py SITE CHAPTER...: writes SITE/index.html, the web edition's first page: every chapter
with its title, and each of its scenes as its picture (SITE/pictures/<chapter>/<scene>.png), its
course section and description, linked to <chapter>.html?scene=<scene>. The lists come from the
chapters' own WebAssembly programs (`--help`, `--list-scenes`, in English and Romanian), run under
Node by common/web/run-node.js: the index names exactly what the pages run. A switch shows the
page in either language (and passes it on: ?lang=ro). Self-contained: no script from elsewhere."""
import html
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))


def run(site, chapter, *args):
    r = subprocess.run(["node", os.path.join(HERE, "run-node.js"), os.path.join(site, chapter + ".js"), *args],
                       capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit("index.py: %s %s failed: %s" % (chapter, " ".join(args), r.stderr.strip()))
    return r.stdout


def scenes(site, chapter, lang):
    out = []
    for line in run(site, chapter, "--list-scenes", "--lang", lang).splitlines():
        parts = line.split(None, 2)
        if len(parts) == 3:
            out.append(parts)
    return out


def title(site, chapter, lang):
    first = run(site, chapter, "--help", "--lang", lang).splitlines()[0]
    return first.split(": ", 1)[1] if ": " in first else first


def both(en, ro):
    return '<span lang="en">%s</span><span lang="ro">%s</span>' % (html.escape(en), html.escape(ro))


def main():
    if len(sys.argv) < 3:
        print("usage: index.py SITE CHAPTER...", file=sys.stderr)
        return 2
    site, chapters = sys.argv[1], sys.argv[2:]
    body = []
    for ch in chapters:
        en, ro = scenes(site, ch, "en"), scenes(site, ch, "ro")
        if [s[0] for s in en] != [s[0] for s in ro]:
            sys.exit("index.py: %s lists different scenes in English and Romanian" % ch)
        body.append('<section><h2><a href="%s.html">%s</a></h2><p>%s <small>(<a href="%s.html?exercise=all">%s</a>, '
                    '<a href="%s.html?example=all">%s</a>)</small></p><div class="scenes">'
                    % (ch, ch, both(title(site, ch, "en"), title(site, ch, "ro")), ch,
                       both("the worked exercises", "exercițiile rezolvate"), ch,
                       both("the examples", "exemplele")))
        for (name, section, desc), (_, _, desc_ro) in zip(en, ro):
            picture = "pictures/%s/%s.png" % (ch, name)
            if not os.path.exists(os.path.join(site, picture)):
                sys.exit("index.py: no picture %s" % picture)
            body.append('<a class="scene" href="%s.html?scene=%s"><img src="%s" alt="%s %s" loading="lazy">'
                        '<b>%s</b> <small>%s</small><br>%s</a>'
                        % (ch, name, picture, ch, name, name, html.escape(section), both(desc, desc_ro)))
        body.append("</div></section>")
    page = """<!doctype html>
<html lang="en">
<head>
<meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<title>OpenGL course labs</title>
<style>
  body { margin: 0 auto; max-width: 1200px; padding: 12px 20px; background: #1e1e1e; color: #ddd; font: 15px sans-serif; }
  a { color: #9cf; }
  h1 { font-size: 26px; } h2 { margin-bottom: 4px; }
  .scenes { display: flex; flex-wrap: wrap; gap: 12px; }
  .scene { width: 220px; text-decoration: none; color: #ddd; font-size: 13px; }
  .scene img { width: 220px; display: block; margin-bottom: 4px; border: 1px solid #444; }
  .scene small { color: #999; }
  html:not(.ro) [lang="ro"], html.ro [lang="en"]:not(html) { display: none; }
  #switch { float: right; }
</style>
</head>
<body>
<p id="switch"><a href="?lang=en">English</a> | <a href="?lang=ro">Română</a></p>
<h1>%s</h1>
<p>%s</p>
%s
<script>
"use strict";
// ?lang=ro: the Romanian texts, and every scene's link opens in Romanian too.
if (new URLSearchParams(location.search).get("lang") === "ro") {
  document.documentElement.classList.add("ro");
  document.documentElement.lang = "ro";
  for (const a of document.querySelectorAll("a[href*='.html']")) a.href += (a.href.includes("?") ? "&" : "?") + "lang=ro";
}
</script>
</body>
</html>
""" % (both("OpenGL course labs", "Laboratoarele cursului de OpenGL"),
       both("Every chapter of the course runs here, in the browser (WebGL 2): choose a scene; in its page "
            "Left / Right change the scene, Tab shows the panel with the parameters and the scene's OpenGL code.",
            "Fiecare capitol al cursului rulează aici, în browser (WebGL 2): alegeți o scenă; în pagina ei "
            "Stânga / Dreapta schimbă scena, Tab arată panoul cu parametrii și codul OpenGL al scenei."),
       "\n".join(body))
    with open(os.path.join(site, "index.html"), "w", encoding="utf-8") as f:
        f.write(page)
    return 0


if __name__ == "__main__":
    sys.exit(main())
