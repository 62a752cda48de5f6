#!/usr/bin/python3
"""A self-contained HTML report of an `rpb experiment` folder (docs/rendering.md, "Reports").

Usage: /usr/bin/python3 scripts/report.py DIR --out DIR/report/ [--rpb EXE] [--worlds W,...]
                                          [--algorithms A,...] [--train-episodes N] [--size WxH]

Writes OUT/index.html and OUT/videos/*.mp4. The page holds, from DIR (as `rpb experiment` and
scripts/plot.py leave it): the plan, the verdicts (figures/verdicts.md), every figure
(figures/*.png, embedded), every table (figures/tables.md), and per world the exact convex
coverage set (`rpb pareto`) drawn with the value vectors of each algorithm's saved coverage set
(`rpb pareto --policy`) and the return of its filmed episode, beside a short video of that policy
(`rpb render`, faststart H.264). The sets are those `rpb experiment` saves: the first run's
`E/W/A/policy-000.rpbcs` with its layout `policy-000.map` (the stationary comparison's first,
docs/experiments.md "Saved coverage sets"); the exact CCS and the video are of that layout. Where
DIR holds no saved set for an algorithm (older folders), it is trained for the video
(`rpb render --algo A --train-episodes N`, the world's first default preference, canonical
layout) and the page says so. Images are embedded as data URIs; the videos lie beside the page in
OUT/videos, so OUT is self-contained and can be moved or served.
Fails with one line and a non-zero exit on a folder that is not an experiment's.
"""
import argparse
import base64
import csv
import html
import io
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile

ALGORITHMS = ["rpb", "rfpb", "sql", "ols", "tlo"]


def fail(message):
    print(f"report.py: {message}", file=sys.stderr)
    sys.exit(1)


def inline(text):
    """Markdown's inline marks that the project's tables use: **bold**, `code`."""
    text = html.escape(text)
    text = re.sub(r"\*\*(.+?)\*\*", r"<b>\1</b>", text)
    return re.sub(r"`(.+?)`", r"<code>\1</code>", text)


def markdown(text):
    """The subset of Markdown that plot.py and verdicts.py write: headings, paragraphs, lists, pipe tables."""
    out, para, lines = [], [], text.splitlines()

    def flush():
        if para:
            out.append(f"<p>{inline(' '.join(para))}</p>")
            para.clear()

    i = 0
    while i < len(lines):
        line = lines[i].rstrip()
        if not line.strip():
            flush()
        elif line.startswith("#"):
            flush()
            level = min(len(line) - len(line.lstrip("#")) + 1, 6)
            out.append(f"<h{level}>{inline(line.lstrip('#').strip())}</h{level}>")
        elif line.startswith("|"):
            flush()
            rows = []
            while i < len(lines) and lines[i].startswith("|"):
                cells = [c.strip() for c in lines[i].strip().strip("|").split("|")]
                if not all(re.fullmatch(r":?-+:?", c) for c in cells):
                    rows.append(cells)
                i += 1
            i -= 1
            table = ["<table>"]
            for r, cells in enumerate(rows):
                tag = "th" if r == 0 else "td"
                table.append("<tr>" + "".join(f"<{tag}>{inline(c)}</{tag}>" for c in cells) + "</tr>")
            table.append("</table>")
            out.append("\n".join(table))
        elif re.match(r"\s*[-*] ", line):
            flush()
            items = []
            while i < len(lines) and re.match(r"\s*[-*] ", lines[i]):
                item = re.sub(r"^\s*[-*] ", "", lines[i])
                items.append(f"<li>{inline(item)}</li>")
                i += 1
            i -= 1
            out.append("<ul>" + "".join(items) + "</ul>")
        else:
            para.append(line.strip())
        i += 1
    flush()
    return "\n".join(out)


def data_uri(path, mime):
    with open(path, "rb") as f:
        return f"data:{mime};base64," + base64.b64encode(f.read()).decode("ascii")


def run(cmd):
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        last = (r.stderr.strip().splitlines() or ["(no message)"])[-1]
        fail(f"{' '.join(cmd[:3])} ... failed: {last}")
    return r.stdout


def read_csv(path):
    with open(path) as f:
        return list(csv.reader(f))


def exact_ccs(rpb, world, layout, tmp):
    """The exact CCS of the layout (the canonical one when None): value vectors, and objective names."""
    path = os.path.join(tmp, f"ccs-{world}.csv")
    run([rpb, "pareto", "--world", world, "--out", path] + (["--map", layout] if layout else []))
    rows = read_csv(path)
    header = rows[0]
    objectives = [h for h in header if not h.startswith("w_") and h != "corner_weights" and h]
    points = [[float(x) for x in row[: len(objectives)]] for row in rows[1:] if row]
    return objectives, points


def learned_values(rpb, world, policy, layout, tmp):
    """The value vectors of the saved coverage set's policies in its layout (`rpb pareto --policy`)."""
    path = os.path.join(tmp, "values.csv")
    run([rpb, "pareto", "--world", world, "--policy", policy, "--out", path] + (["--map", layout] if layout else []))
    rows = read_csv(path)
    m = sum(1 for h in rows[0] if not h.startswith("w_") and h != "value")
    return [[float(x) for x in row[:m]] for row in rows[1:] if row]


def same_text(a, b):
    """Whether two optional files hold the same text (both None: the canonical layout)."""
    if a is None or b is None:
        return a is b
    with open(a) as f, open(b) as g:
        return f.read() == g.read()


# Which experiment's saved set is filmed, first found first: the stationary comparison, then the others.
EXPERIMENT_ORDER = ["stationary", "nonstationary", "baselines", "init", "phi", "robustness", "distance"]


def find_policy(folder, world, algo):
    """The saved coverage set of `algo` in `world` and its layout (or None): (set, map or None)."""
    found = []
    for root, dirs, files in os.walk(folder):
        dirs[:] = sorted(d for d in dirs if not d.startswith("."))
        for name in sorted(files):
            if not name.endswith(".rpbcs"):
                continue
            path = os.path.join(root, name)
            parts = os.path.relpath(path, folder).split(os.sep)
            if name == f"{world}-{algo}.rpbcs" or (len(parts) >= 3 and parts[-3:-1] == [world, algo]):
                rank = EXPERIMENT_ORDER.index(parts[0]) if parts[0] in EXPERIMENT_ORDER else len(EXPERIMENT_ORDER)
                layout = path[: -len(".rpbcs")] + ".map"
                found.append((rank, path, layout if os.path.isfile(layout) else None))
    return min(found)[1:] if found else (None, None)


def film(rpb, folder, world, algo, policy, layout, backend, out, size, train_episodes):
    width, height = size
    cmd = [rpb, "render", "--world", world, "--backend", backend, "--episodes", "1", "--seed", "1",
           "--width", str(width), "--height", str(height), "--out", out]
    if layout:
        cmd += ["--map", layout, "--fixed-start"]
    cmd += ["--policy", policy] if policy else ["--algo", algo, "--train-episodes", str(train_episodes)]
    text = run(cmd)
    returns = [[float(x) for x in m.group(1).split(",")]
               for m in re.finditer(r"return \[([^\]]*)\]", text)]
    source = (f"saved coverage set {html.escape(os.path.relpath(policy, folder))}"
              + (" in its run's layout" if layout else "") if policy else
              f"trained for this report: {train_episodes} episodes at the first default preference "
              "(the experiment folder keeps no coverage set for it)")
    return returns, source


def ccs_figure(world, objectives, points, learned, achieved):
    """A PNG (bytes) of the exact CCS with each algorithm's learned set (its policies' value
    vectors, filled markers) and its filmed episode's return (hollow); None past 2 objectives."""
    if len(objectives) != 2:
        return None
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(5.2, 3.9), dpi=100)
    pts = sorted(points)
    ax.plot([p[0] for p in pts], [p[1] for p in pts], "o-", color="black", label="exact CCS", zorder=2)
    markers = "s^vDP"
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for k, algo in enumerate(achieved):
        colour, marker = colours[k % len(colours)], markers[k % len(markers)]
        values = learned.get(algo, [])
        if values:
            ax.scatter([v[0] for v in values], [v[1] for v in values], marker=marker, s=70, zorder=3,
                       color=colour, label=f"{algo}: learned set ({len(values)})")
        for j, r in enumerate(achieved[algo]):
            ax.scatter([r[0]], [r[1]], marker=marker, s=140, zorder=4, facecolors="none", edgecolors=colour,
                       linewidths=1.5, label=f"{algo}: filmed episode" if j == 0 else None)
    ax.set_xlabel(objectives[0])
    ax.set_ylabel(objectives[1])
    ax.set_title(f"{world}: exact CCS and the learned sets")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7)
    fig.tight_layout()
    buf = io.BytesIO()
    fig.savefig(buf, format="png")
    plt.close(fig)
    return buf.getvalue()


STYLE = """
body { font-family: sans-serif; margin: 2em auto; max-width: 1200px; color: #222; }
table { border-collapse: collapse; margin: 1em 0; font-size: 0.85em; }
td, th { border: 1px solid #ccc; padding: 3px 6px; vertical-align: top; }
th { background: #f0f0f0; }
figure { display: inline-block; margin: 0.5em; vertical-align: top; }
figure img { max-width: 560px; }
.world { display: flex; flex-wrap: wrap; gap: 1em; align-items: flex-start; }
video { width: 480px; background: #000; }
.note { color: #555; font-size: 0.9em; }
"""


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("folder")
    ap.add_argument("--out", required=True)
    ap.add_argument("--rpb", default=os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "build", "apps", "rpb"))
    ap.add_argument("--worlds", help="worlds to film (default: the plan's)")
    ap.add_argument("--algorithms", help="algorithms to film (default: " + ",".join(ALGORITHMS) + ")")
    ap.add_argument("--train-episodes", type=int, default=400)
    ap.add_argument("--size", default="480x360")
    a = ap.parse_args()
    folder = a.folder
    plan_path = os.path.join(folder, "plan.json")
    if not os.path.isfile(plan_path):
        fail(f"'{folder}' is no experiment folder (no plan.json)")
    try:
        with open(plan_path) as f:
            plan = json.load(f)
    except (OSError, ValueError) as e:
        fail(f"cannot read '{plan_path}': {e}")
    m = re.fullmatch(r"(\d+)x(\d+)", a.size)
    if not m:
        fail(f"--size '{a.size}' must be WIDTHxHEIGHT")
    size = (int(m.group(1)), int(m.group(2)))
    if any(v < 16 or v > 8192 or v % 2 for v in size):
        fail(f"--size '{a.size}' must be even and 16 to 8192 pixels per side")
    if not (os.path.isfile(a.rpb) and os.access(a.rpb, os.X_OK)):
        fail(f"no rpb executable at '{a.rpb}' (scripts/build.sh builds it; --rpb names another)")
    try:
        known = [w["world"] for w in json.loads(subprocess.run([a.rpb, "worlds", "--json"], capture_output=True,
                                                             text=True, check=True).stdout)]
    except (OSError, ValueError, KeyError, TypeError, subprocess.CalledProcessError) as e:
        fail(f"'{a.rpb} worlds --json' did not list the worlds: {e}")
    worlds = a.worlds.split(",") if a.worlds else plan.get("worlds", [])
    for w in worlds:
        if w not in known:
            fail(f"unknown world '{w}' (expected one of {', '.join(known)})")
    algorithms = a.algorithms.split(",") if a.algorithms else ALGORITHMS
    for algo in algorithms:
        if algo not in ALGORITHMS:
            fail(f"unknown algorithm '{algo}' (expected one of {', '.join(ALGORITHMS)})")
    backend = plan.get("backend", "grid")
    figures = os.path.join(folder, "figures")
    # The report is built in a folder of its own beside OUT and takes OUT's place only once whole:
    # a run that fails leaves an existing report as it was, and no partial one.
    out = os.path.normpath(a.out)
    parent = os.path.dirname(os.path.abspath(out))
    if os.path.exists(out) and not os.path.isdir(out):
        fail(f"--out '{a.out}' is a file, not a folder")
    if os.path.isdir(out) and os.listdir(out) and not os.path.isfile(os.path.join(out, "index.html")):
        fail(f"--out '{a.out}' holds files but no report: give a new folder or a report's")
    if not os.path.isdir(parent):
        fail(f"cannot write '{a.out}': folder '{parent}' does not exist")
    try:
        staging = tempfile.mkdtemp(prefix="." + os.path.basename(out) + ".partial-", dir=parent)
    except OSError as e:
        fail(f"cannot write '{a.out}': {e.strerror}")
    try:
        figure_count = write_report(a, folder, plan, worlds, algorithms, backend, figures, size, staging)
        if os.path.isdir(out):
            old = staging + ".old"
            os.rename(out, old)
            try:
                os.rename(staging, out)
            except OSError:
                os.rename(old, out)  # the earlier report back in its place
                raise
            shutil.rmtree(old)
        else:
            os.rename(staging, out)
    except OSError as e:
        fail(f"cannot write '{a.out}': {e.strerror or e}")
    finally:
        if os.path.isdir(staging):
            shutil.rmtree(staging, ignore_errors=True)
    print(f"wrote {os.path.join(a.out, 'index.html')} ({figure_count} figures, "
          f"{len(worlds) * len(algorithms)} videos)")


def write_report(a, folder, plan, worlds, algorithms, backend, figures, size, out):
    """Writes the page and its videos into the folder `out`; returns how many figures it holds."""
    os.makedirs(os.path.join(out, "videos"))

    body = [f"<h1>Experiment report: {html.escape(os.path.basename(os.path.normpath(folder)))}</h1>"]
    body.append("<p class=note>" + html.escape(
        f"experiments {', '.join(plan.get('experiments', []))}; worlds {', '.join(plan.get('worlds', []))}; "
        f"backend {backend}; scale {plan.get('scale', '?')}; configuration {plan.get('config', '?')}; "
        f"seed {plan.get('seed', '?')}") + "</p>")
    timing = os.path.join(folder, "timing.json")
    if os.path.isfile(timing):
        with open(timing) as f:
            t = json.load(f)
        parts = {k: v for k, v in t.items() if k in plan.get("experiments", []) and isinstance(v, (int, float))}
        if parts:
            body.append("<p class=note>" + html.escape(
                "time per experiment: " + ", ".join(f"{k} {v / 60:.1f} min" for k, v in parts.items())
                + f"; {sum(parts.values()) / 60:.1f} min in all") + "</p>")
    verdicts = os.path.join(figures, "verdicts.md")
    if os.path.isfile(verdicts):
        with open(verdicts) as f:
            body.append("<section id=verdicts>" + markdown(f.read()) + "</section>")
    else:
        body.append("<p class=note>No verdicts: this folder has no figures/verdicts.md (on an "
                    "<code>rpb experiment all</code> folder, <code>scripts/verdicts.py DIR --out "
                    "DIR/figures/verdicts.md</code> writes it).</p>")

    pngs = sorted(n for n in os.listdir(figures) if n.endswith(".png")) if os.path.isdir(figures) else []
    if pngs:
        body.append("<h2>Figures</h2>")
        for n in pngs:
            body.append(f"<figure><img alt='{html.escape(n)}' src='{data_uri(os.path.join(figures, n), 'image/png')}'>"
                        f"<figcaption>{html.escape(n)}</figcaption></figure>")

    body.append("<h2>Coverage sets and the learned policies, per world</h2>")
    with tempfile.TemporaryDirectory() as tmp:
        for world in worlds:
            found = {algo: find_policy(folder, world, algo) for algo in algorithms}
            # The exact CCS of the layout the saved sets were learned in (the first found; the
            # canonical layout when none is saved).
            layouts = [layout for _, layout in found.values() if layout]
            layout = layouts[0] if layouts else None
            objectives, points = exact_ccs(a.rpb, world, layout, tmp)
            achieved, learned, cells = {}, {}, []
            for algo in algorithms:
                policy, own = found[algo]
                own_note = ("" if not policy or same_text(own, layout) else
                            " (learned in another layout than the CCS drawn: its set is not drawn there)")
                name = f"{world}-{algo}.mp4"
                returns, source = film(a.rpb, folder, world, algo, policy, own, backend,
                                       os.path.join(out, "videos", name), size, a.train_episodes)
                achieved[algo] = returns
                if policy and not own_note:
                    learned[algo] = learned_values(a.rpb, world, policy, own, tmp)
                ret = ", ".join(f"{x:g}" for x in returns[0]) if returns else "?"
                count = (f"; its set holds {len(learned[algo])} polic{'y' if len(learned[algo]) == 1 else 'ies'}"
                         if algo in learned else "")
                cells.append(f"<figure><video controls muted preload=auto src='videos/{name}'></video>"
                             f"<figcaption><b>{html.escape(algo)}</b>: filmed return [{ret}]{count}<br>"
                             f"<span class=note>{source}{own_note}</span></figcaption></figure>")
            body.append(f"<h3>{html.escape(world)}</h3><div class=world>")
            png = ccs_figure(world, objectives, points, learned, achieved)
            where = (f"the layout of {html.escape(os.path.relpath(layout, folder))}" if layout
                     else "the canonical layout")
            if png:
                body.append("<figure><img alt='exact CCS of " + html.escape(world) + "' src='data:image/png;base64,"
                            + base64.b64encode(png).decode("ascii") + "'><figcaption>exact CCS ("
                            + html.escape(", ".join(objectives)) + f") of {where}</figcaption></figure>")
            rows = "".join("<tr>" + "".join(f"<td>{x:g}</td>" for x in p) + "</tr>" for p in points)
            body.append("<table><tr>" + "".join(f"<th>{html.escape(o)}</th>" for o in objectives) + "</tr>"
                        + rows + "</table>")
            body.extend(cells)
            body.append("</div>")

    tables = os.path.join(figures, "tables.md")
    if os.path.isfile(tables):
        with open(tables) as f:
            body.append("<h2>Tables</h2><section id=tables>" + markdown(f.read()) + "</section>")

    page = ("<!doctype html>\n<html lang=en><head><meta charset=utf-8>"
            f"<title>rpb report: {html.escape(os.path.basename(os.path.normpath(folder)))}</title>"
            f"<style>{STYLE}</style></head><body>\n" + "\n".join(body) + "\n</body></html>\n")
    with open(os.path.join(out, "index.html"), "w") as f:
        f.write(page)
    return len(pngs)


if __name__ == "__main__":
    main()
