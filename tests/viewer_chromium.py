#!/usr/bin/python3
"""The browser viewer of `whip animate --out FILE.html` in headless Chromium (ctest viewer_chromium).

    tests/viewer_chromium.py WHIP CHROMIUM [--shift]

Writes a planar and a spatial trajectory CSV with `whip evaluate`, their pages with `whip animate`,
and loads each page in headless Chromium with a probe script appended: it seeks to t* and to a
time between samples and writes window.whipViewer's time and tip into the DOM (--dump-dom). t*
and the tips are computed here from the CSV alone (the tip's closest approach to the target
columns) and compared: time to 1e-9 s, tip to 2e-7 m (the page rounds to 1e-7 m). The planar page
is loaded twice, the second time with WebGL off (--disable-3d-apis): its state must still work,
and it must say that WebGL is off. Nothing is compared in pixels.

--shift moves the page's embedded samples one step later against their times before loading it
(ctest viewer_chromium_shifted, WILL_FAIL): the same comparison must then fail.
"""
import csv
import json
import math
import os
import re
import subprocess
import sys
import tempfile

PROBE = """<script>(function () {
  var v = window.whipViewer, r = {};
  try {
    var out = [];
    [%s].forEach(function (t) { v.seek(t); out.push({time: v.time, tip: v.tip.slice()}); });
    r = {seeks: out, tStar: v.tStar, webgl: v.webgl, samples: v.samples};
  } catch (e) { r = {error: String(e)}; }
  var pre = document.createElement("pre"); pre.id = "whip-probe"; pre.textContent = JSON.stringify(r);
  document.body.appendChild(pre);
})();</script>"""


def fail(message):
    print(f"viewer_chromium: FAIL: {message}")
    sys.exit(1)


def read_csv(path):
    with open(path) as f:
        rows = list(csv.reader(line for line in f if not line.startswith("#")))
    col = {h: i for i, h in enumerate(rows[0])}
    data = [[float(v) for v in r] for r in rows[1:]]
    t = [r[col["t"]] for r in data]
    tip = [[r[col[f"tip_{c}"]] for c in "xyz"] for r in data]
    target = [data[0][col[f"target_{c}"]] for c in "xyz"]
    return t, tip, target


def shift_page(page):
    """The page with its samples moved one step later: sample k shows what was sample k - 1."""
    m = re.search(r'(<script id="whip-data" type="application/json">)(.*?)(</script>)', page, re.S)
    data = json.loads(m.group(2))
    data["points"] = data["points"][:1] + data["points"][:-1]
    return page[:m.start(2)] + json.dumps(data, separators=(",", ":")) + page[m.end(2):]


def probe(chromium, page, times, workdir, webgl=True):
    path = os.path.join(workdir, "probe.html")
    i = page.rindex("</body>")
    with open(path, "w") as f:
        f.write(page[:i] + PROBE % ",".join(repr(t) for t in times) + page[i:])
    args = [chromium, "--headless", "--no-sandbox", f"--user-data-dir={workdir}/profile", "--dump-dom",
            "file://" + path]
    if not webgl:
        args.insert(2, "--disable-3d-apis")
    dom = subprocess.run(args, capture_output=True, text=True, timeout=120).stdout
    m = re.search(r'<pre id="whip-probe">(.*?)</pre>', dom, re.S)
    if not m:
        fail(f"no probe result in the page's DOM ({len(dom)} characters dumped)")
    result = json.loads(m.group(1).replace("&quot;", '"').replace("&amp;", "&"))
    if "error" in result:
        fail(f"the probe script failed: {result['error']}")
    return result


def check_page(whip, chromium, csv_path, html, workdir, shift, webgl=True):
    t, tip, target = read_csv(csv_path)
    dist = [math.dist(p, target) for p in tip]
    k_star = min(range(len(t)), key=dist.__getitem__)
    k_mid = len(t) // 3
    with open(html) as f:
        page = f.read()
    if shift:
        page = shift_page(page)
    between = (t[k_mid] + t[k_mid + 1]) / 2  # between samples: the page shows sample k_mid
    r = probe(chromium, page, [t[k_star], between], workdir, webgl)
    if r["samples"] != len(t):
        fail(f"{html}: {r['samples']} samples in the page, the CSV has {len(t)}")
    if abs(r["tStar"] - t[k_star]) > 1e-9:
        fail(f"{html}: the page's t* {r['tStar']} s, the CSV's closest approach is at {t[k_star]} s")
    for (k, label), seen in zip(((k_star, "t*"), (k_mid, "between samples")), r["seeks"]):
        err = math.dist(seen["tip"], tip[k])
        if abs(seen["time"] - t[k]) > 1e-9 or err > 2e-7:
            fail(f"{html}: seek to {label}: the page shows t = {seen['time']} s, tip {seen['tip']}; the CSV's "
                 f"sample is t = {t[k]} s, tip {tip[k]} ({err:.3g} m apart)")
    if not webgl and r["webgl"]:
        fail(f"{html}: with --disable-3d-apis the page still reports WebGL")
    print(f"{html}: t* = {t[k_star]} s, L* = {dist[k_star]:.6f} m, tip at t* and between samples as in the CSV "
          f"(WebGL {'on' if r['webgl'] else 'off'})")


def run(cmd):
    p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode != 0:
        fail(f"{' '.join(cmd)}: exit {p.returncode}: {p.stderr.strip()}")


def main():
    whip, chromium = sys.argv[1], sys.argv[2]
    shift = "--shift" in sys.argv[3:]
    with tempfile.TemporaryDirectory() as d:
        cases = [("planar", ["--task", "planar", "--whip", "fitted", "--params=-1.367,0.015,1.571,0.054,0.810",
                             "--duration", "2"]),
                 ("spatial", ["--task", "spatial", "--target-index", "1", "--params", "thesis", "--duration", "1.5"])]
        for name, task in cases:
            csv_path, html = os.path.join(d, f"{name}.csv"), os.path.join(d, f"{name}.html")
            run([whip, "evaluate", *task, "--out", csv_path, "--sample-rate", "200"])
            run([whip, "animate", csv_path, "--out", html])
            check_page(whip, chromium, csv_path, html, d, shift)
            if name == "planar":
                check_page(whip, chromium, csv_path, html, d, shift, webgl=False)
    print("viewer_chromium: ok")


if __name__ == "__main__":
    main()
