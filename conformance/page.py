"""The report's single HTML page: self-contained (inline CSS and script, pictures as
files beside it), so it works offline from the folder it was written to.

The table is written as plain HTML, so it reads without script too; the script adds
sorting (click a column head) and the scene view (click a row, or open
``index.html#scene=NAME``): POV-Ray | povrs | difference ×8 | SSIM map | FLIP map, a
button that swaps the first two in place, and the command lines that reproduce them.
Each picture marks itself ``data-state="loaded"`` or ``"broken"``, which the browser
test reads back.
"""

from __future__ import annotations

import json
from html import escape
from typing import Any

_COLUMNS = (
    # (head, key into the row's numbers, digits)
    ("SSIM", "ssim", 4),
    ("worst 8×8", "worst_block_ssim", 3),
    ("off > 2 (%)", "pct_off", 2),
    ("MAE", "mae", 4),
    ("FLIP", "flip", 4),
)

_CSS = """
body{font:14px/1.4 system-ui,sans-serif;margin:1em;color:#222}
h1{font-size:1.4em;margin:.2em 0} table{border-collapse:collapse}
th,td{padding:2px 6px;border-bottom:1px solid #ddd;text-align:right;white-space:nowrap}
th{cursor:pointer;background:#f0f0f0;position:sticky;top:0} td.name{text-align:left}
tr.scene{cursor:pointer} tr.scene:hover{background:#f6f6ff} tr.open{background:#e6ecff}
.pass{color:#070} .fail{color:#b00} td.thumb img{height:30px;image-rendering:pixelated}
#view{border:1px solid #bbb;padding:.5em;margin:.8em 0;background:#fafafa}
#pictures{display:flex;gap:6px} #pictures figure{flex:1;margin:0;text-align:center}
#pictures img{width:100%;image-rendering:pixelated;border:1px solid #ccc}
pre{white-space:pre-wrap;background:#eee;padding:4px;font-size:12px}
.summary td,.summary th{text-align:right} .summary th{white-space:normal;max-width:9em}
.summary td.name{text-align:left} .figs img{margin-right:1em;max-width:45%}
"""

_SCRIPT = r"""
const data = JSON.parse(document.getElementById('data').textContent);
const byName = new Map(data.scenes.map(s => [s.name, s]));
function mark(img) {
  img.dataset.state = 'loading';
  img.addEventListener('load', () => { img.dataset.state = 'loaded'; });
  img.addEventListener('error', () => { img.dataset.state = 'broken'; });
  if (img.complete && img.naturalWidth > 0) img.dataset.state = 'loaded';
}
document.querySelectorAll('img').forEach(mark);
function sortBy(th) {
  const table = th.closest('table'), body = table.tBodies[0];
  const col = th.cellIndex, dir = th.dataset.dir === 'asc' ? 'desc' : 'asc';
  table.querySelectorAll('th').forEach(h => delete h.dataset.dir);
  th.dataset.dir = dir;
  const key = tr => {
    const v = tr.cells[col].dataset.v ?? tr.cells[col].textContent;
    const n = parseFloat(v);
    return isNaN(n) ? v : n;
  };
  const rows = [...body.rows].sort((a, b) => {
    const x = key(a), y = key(b);
    const c = typeof x === typeof y ? (x < y ? -1 : x > y ? 1 : 0)
                                    : (typeof x === 'number' ? -1 : 1);
    return dir === 'asc' ? c : -c;
  });
  rows.forEach(r => body.appendChild(r));
}
document.querySelectorAll('#scenes th')
  .forEach(th => th.addEventListener('click', () => sortBy(th)));
const labels = {reference: 'POV-Ray', candidate: 'povrs', difference: 'difference ×8',
                ssim: 'SSIM map', flip: 'FLIP map'};
function text(tag, content) {
  const e = document.createElement(tag);
  e.textContent = content;
  return e;
}
function open(name) {
  const s = byName.get(name), view = document.getElementById('view');
  if (!s) return;
  document.querySelectorAll('tr.open').forEach(r => r.classList.remove('open'));
  const row = document.querySelector(`tr[data-scene="${CSS.escape(name)}"]`);
  if (row) row.classList.add('open');
  view.replaceChildren(text('h2', `${s.verdict} ${s.name}`));
  if (s.description) view.append(text('p', s.description));
  const figs = document.createElement('div');
  figs.id = 'pictures';
  for (const kind of Object.keys(labels)) {
    if (!s.images[kind]) continue;
    const fig = document.createElement('figure'), img = document.createElement('img');
    img.src = s.images[kind]; img.alt = labels[kind]; img.dataset.kind = kind; mark(img);
    fig.append(img, text('figcaption', labels[kind]));
    figs.append(fig);
  }
  view.append(figs);
  if (s.images.reference && s.images.candidate) {
    const b = text('button', 'swap POV-Ray ⇄ povrs');
    b.id = 'swap';
    b.addEventListener('click', () => {
      const [a, c] = ['reference', 'candidate']
        .map(k => figs.querySelector(`img[data-kind="${k}"]`));
      [a.src, c.src] = [c.src, a.src];
      const [fa, fc] = [a, c].map(i => i.nextElementSibling);
      [fa.textContent, fc.textContent] = [fc.textContent, fa.textContent];
    });
    view.append(b);
  }
  view.append(text('pre', s.message));
  if (s.warnings.length) view.append(text('pre', 'povrs warnings:\n' + s.warnings.join('\n')));
  view.append(text('p', 'Reproduce the pair:'),
              text('pre', `${s.commands.reference}\n${s.commands.candidate}`));
  view.hidden = false;
}
document.querySelectorAll('tr.scene').forEach(tr => tr.addEventListener('click', () => {
  history.replaceState(null, '', '#scene=' + encodeURIComponent(tr.dataset.scene));
  open(tr.dataset.scene);
}));
const wanted = decodeURIComponent((location.hash.match(/^#scene=(.*)$/) || [])[1] || '');
if (wanted) open(wanted);
"""


def html(data: dict[str, Any]) -> str:
    """The page for a report's data (see ``report.write_report``)."""
    payload = json.dumps(data).replace("</", "<\\/")
    parts = [
        "<!doctype html><html lang='en'><meta charset='utf-8'>",
        f"<title>{escape(data['title'])}</title><style>{_CSS}</style>",
        f"<h1>{escape(data['title'])}</h1>",
        (
            f"<p>{len(data['scenes'])} scenes: {escape(data['totals'])}. {_elapsed(data)}"
            f"Generated {escape(data['generated'])}.</p>"
        ),
        _settings(data),
        _summary_table(data["summary"]),
        "<div class='figs'>",
        *(
            f"<img src='{escape(f['image'])}' alt='{escape(name)}'>"
            for name, f in data["figures"].items()
        ),
        "</div><div id='view' hidden></div>",
        _scene_table(data["scenes"]),
        f"<script type='application/json' id='data'>{payload}</script>",
        f"<script>{_SCRIPT}</script></html>",
    ]
    return "\n".join(parts) + "\n"


def _elapsed(data: dict[str, Any]) -> str:
    seconds = data.get("elapsed_seconds")
    return "" if seconds is None else f"Wall time {seconds:.0f} s. "


def _settings(data: dict[str, Any]) -> str:
    ssim = ", ".join(f"{k}={v}" for k, v in data["ssim_settings"].items())
    items = [f"<li>{escape(str(k))}: {escape(str(v))}</li>" for k, v in data["settings"].items()]
    items.append(f"<li>SSIM: skimage structural_similarity, float RGB, {escape(ssim)}</li>")
    items.append(
        "<li>worst 8×8: the lowest mean SSIM of any 8×8 block (SPEC 511.povray_r passes a"
        " render when every block is above 0.996); off &gt; 2: pixels with a channel off by"
        " more than 2/255; FLIP: mean NVIDIA FLIP error (LDR)</li>"
    )
    return f"<ul>{''.join(items)}</ul>"


def _summary_table(summary: dict[str, Any]) -> str:
    groups = summary["groups"]
    head = "".join(f"<th>{escape(g)}</th>" for g in groups)
    rows = [f"<tr><td class='name'><b>all</b></td>{_counts(summary['counts'], groups)}</tr>"]
    if len(summary["folders"]) > 1:
        rows += [
            f"<tr><td class='name'>{escape(f)}</td>{_counts(c, groups)}</tr>"
            for f, c in summary["folders"].items()
        ]
    return (
        f"<table class='summary'><thead><tr><th>{escape(summary['group_by'])}</th>{head}"
        f"</tr></thead><tbody>{''.join(rows)}</tbody></table>"
    )


def _counts(counts: dict[str, int], groups: list[str]) -> str:
    return "".join(f"<td>{counts.get(g, 0)}</td>" for g in groups)


def _scene_table(scenes: list[dict[str, Any]]) -> str:
    bucketed = any(s["bucket"] for s in scenes)
    heads = ["", "scene", "verdict", *(["bucket"] if bucketed else [])]
    heads += [h for h, _, _ in _COLUMNS]
    heads += ["POV-Ray s", "povrs s", "ratio", "warnings", "unsupported", "povrs"]
    head = "".join(f"<th>{escape(h)}</th>" for h in heads)
    rows = [_scene_row(s, bucketed) for s in scenes]
    return (
        f"<table id='scenes'><thead><tr>{head}</tr></thead><tbody>{''.join(rows)}</tbody></table>"
    )


def _scene_row(s: dict[str, Any], bucketed: bool) -> str:
    ok = s["passed"]
    cells = [
        f"<td class='{'pass' if ok else 'fail'}' data-v='{int(ok)}'>{'✔' if ok else '✘'}</td>",
        f"<td class='name'>{escape(s['name'])}</td>",
        f"<td>{escape(s['verdict'])}</td>",
    ]
    if bucketed:
        cells.append(f"<td class='name'>{escape(s['bucket'] or '')}</td>")
    metrics = s["metrics"] or {}
    cells += [_number(metrics.get(key), digits) for _, key, digits in _COLUMNS]
    cells += [
        _number(s["reference_seconds"], 2),
        _number(s["candidate_seconds"], 2),
        _number(s["time_ratio"], 2),
        _number(len(s["warnings"]), 0),
        _number(len(s["unsupported"]), 0),
    ]
    thumb = s["images"].get("candidate")
    img = f"<img loading='lazy' src='{escape(thumb)}' alt=''>" if thumb else ""
    cells.append(f"<td class='thumb'>{img}</td>")
    return f"<tr class='scene' data-scene='{escape(s['name'])}'>{''.join(cells)}</tr>"


def _number(value: float | None, digits: int) -> str:
    if value is None:
        return "<td data-v=''>–</td>"
    return f"<td data-v='{value!r}'>{value:.{digits}f}</td>"
