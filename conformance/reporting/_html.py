"""report.html: one self-contained page a person reads (interfaces.md, "Report directory").

Built from the report.json document alone, so that ``meca-conformance report REPORT --html OUT`` can
rebuild it. No network and no external asset: CSS, SVG and the little script that filters the table are
inline. Every text that may come from the endpoint (banner, observed messages, reasons, excerpts) goes
through :func:`_text`, which escapes it for HTML; a Content-Security-Policy lets only the page's own
script (its nonce) run, so an escaping slip could still not execute the endpoint's markup.
"""

from __future__ import annotations

import html
import math
import secrets
from collections import Counter
from collections.abc import Iterable, Mapping, Sequence
from typing import Any

#: Outcomes in the order the page shows them, with the label of their count.
OUTCOMES: tuple[tuple[str, str, str], ...] = (
    ("passed", "passed", "passed"),
    ("deviation", "deviations", "deviation"),
    ("expected-deviation", "expected_deviations", "expected deviation"),
    ("informational", "informational", "informational"),
    ("blocked", "blocked", "blocked"),
    ("skipped", "skipped", "skipped"),
    ("error", "errors", "error"),
)

EXIT_MEANING = {
    0: "conformant: no unexpected deviation",
    1: "unexpected deviations found",
    2: "the run failed: usage error, unreachable endpoint or a suite/link error",
}

_STYLE = """
:root { --ok:#1a7f37; --bad:#cf222e; --warn:#9a6700; --muted:#57606a; --line:#d0d7de; --bg:#f6f8fa; }
* { box-sizing: border-box; }
body { font: 14px/1.45 system-ui, -apple-system, "Segoe UI", sans-serif; margin: 0; color: #1f2328; }
header { padding: 16px 24px; border-bottom: 1px solid var(--line); background: var(--bg); }
main { padding: 0 24px 48px; max-width: 1400px; }
h1 { font-size: 20px; margin: 0 0 8px; } h2 { font-size: 17px; margin: 28px 0 8px; }
h3 { font-size: 15px; margin: 16px 0 6px; }
code, pre, .mono { font-family: ui-monospace, SFMono-Regular, Menlo, Consolas, monospace; font-size: 12.5px; }
pre { background: var(--bg); border: 1px solid var(--line); padding: 8px; overflow-x: auto;
      white-space: pre-wrap; word-break: break-all; margin: 4px 0; }
table { border-collapse: collapse; margin: 6px 0; }
th, td { border-bottom: 1px solid var(--line); padding: 3px 8px; text-align: left; vertical-align: top; }
th { background: var(--bg); position: sticky; top: 0; }
.verdict { display: inline-block; padding: 4px 10px; border-radius: 6px; color: #fff; font-weight: 600; }
.exit-0 { background: var(--ok); } .exit-1 { background: var(--bad); } .exit-2 { background: var(--warn); }
.counts { display: flex; flex-wrap: wrap; gap: 8px; margin: 12px 0 0; padding: 0; list-style: none; }
.counts button { border: 1px solid var(--line); background: #fff; border-radius: 6px; padding: 6px 12px;
                 cursor: pointer; font: inherit; text-align: left; }
.counts .n { display: block; font-size: 20px; font-weight: 600; }
.o-passed { color: var(--ok); } .o-deviation, .o-error { color: var(--bad); }
.o-blocked, .o-expected-deviation, .o-skipped { color: var(--warn); }
.o-informational { color: var(--muted); }
.deviation { border: 1px solid var(--line); border-left: 4px solid var(--bad); border-radius: 6px;
             padding: 8px 12px; margin: 10px 0; }
.deviation.expected { border-left-color: var(--warn); }
.finding dt { font-weight: 600; float: left; width: 100px; clear: left; }
.finding dd { margin: 0 0 2px 108px; }
.filters { display: flex; flex-wrap: wrap; gap: 12px; align-items: end; margin: 8px 0; }
.filters label { display: flex; flex-direction: column; font-size: 12px; color: var(--muted); }
.muted { color: var(--muted); }
.bar { background: var(--line); height: 8px; width: 160px; display: inline-block; }
.bar > span { background: var(--ok); height: 8px; display: block; }
.statement { border: 1px solid var(--line); border-radius: 6px; padding: 8px 12px; background: var(--bg); }
svg text { font: 11px system-ui, sans-serif; fill: #1f2328; }
.lane { stroke: var(--line); } .axis { stroke: #8c959f; } .period { fill: #0969da; }
.ev-stimulus { fill: #8250df; } .ev-tx { fill: #0969da; }
.ev-rx { fill: var(--ok); } .ev-conn { fill: #8c959f; }
"""

_SCRIPT = """
(function () {
  var table = document.getElementById('requirements');
  if (!table) { return; }
  var rows = Array.prototype.slice.call(table.tBodies[0].rows);
  var outcome = document.getElementById('filter-outcome');
  var section = document.getElementById('filter-section');
  var marker = document.getElementById('filter-marker'), text = document.getElementById('filter-text');
  var shown = document.getElementById('rows-shown');
  function apply() {
    var o = outcome.value, s = section.value, m = marker.value, q = text.value.toLowerCase(), n = 0;
    rows.forEach(function (row) {
      var ok = (!o || row.dataset.outcome === o) && (!s || row.dataset.section === s)
        && (!m || (' ' + row.dataset.markers + ' ').indexOf(' ' + m + ' ') >= 0)
        && (!q || row.textContent.toLowerCase().indexOf(q) >= 0);
      row.hidden = !ok;
      if (ok) { n += 1; }
    });
    shown.textContent = String(n);
  }
  [outcome, section, marker].forEach(function (el) { el.addEventListener('change', apply); });
  text.addEventListener('input', apply);
  Array.prototype.forEach.call(document.querySelectorAll('[data-show-outcome]'), function (button) {
    button.addEventListener('click', function () {
      outcome.value = button.dataset.showOutcome;
      apply();
      table.scrollIntoView();
    });
  });
  apply();
})();
"""


def _text(value: object) -> str:
    """``value`` as HTML text: every ``<``, ``&`` and quote escaped (endpoint texts included)."""
    return html.escape("" if value is None else str(value), quote=True)


def _dict(value: object) -> Mapping[str, Any]:
    return value if isinstance(value, Mapping) else {}


def _list(value: object) -> list[Any]:
    return list(value) if isinstance(value, list) else []


def _number(value: object) -> float | None:
    return float(value) if isinstance(value, int | float) and not isinstance(value, bool) else None


def _rows(pairs: Iterable[tuple[str, object]]) -> str:
    return "".join(
        f'<tr id="meta-{_text(k.replace(" ", "-"))}"><th scope=row>{_text(k)}</th><td>{_text(v)}</td></tr>'
        for k, v in pairs
    )


def render_html(report: Mapping[str, Any]) -> str:
    """The page for one report.json document (complete or not)."""
    nonce = secrets.token_urlsafe(16)
    suite, target, summary = (
        _dict(report.get("suite")),
        _dict(report.get("target")),
        _dict(report.get("summary")),
    )
    cases = [case for case in _list(report.get("cases")) if isinstance(case, Mapping)]
    exit_code = suite.get("exit_code")
    title = f"meca-conformance report — {target.get('host', '?')}"
    parts = [
        "<!DOCTYPE html>",
        '<html lang="en"><head><meta charset="utf-8">',
        '<meta http-equiv="Content-Security-Policy" content="default-src \'none\'; '
        f"style-src 'unsafe-inline'; script-src 'nonce-{nonce}'; img-src data:\">",
        '<meta name="viewport" content="width=device-width, initial-scale=1">',
        f"<title>{_text(title)}</title><style>{_STYLE}</style></head><body>",
        "<header>",
        "<h1>meca-conformance report</h1>",
        _verdict(exit_code, suite, report.get("error")),
        _counts(summary),
        "</header><main>",
        _qualification(_dict(report.get("qualification"))),
        _metadata(suite, target, _dict(report.get("baseline"))),
        _deviations(cases),
        _not_judged(cases),
        _requirement_table(cases),
        _coverage(_dict(report.get("coverage"))),
        _monitoring(_dict(report.get("monitoring"))),
        _timelines(cases),
        "</main>",
        f'<script nonce="{nonce}">{_SCRIPT}</script>',
        "</body></html>",
    ]
    return "\n".join(parts) + "\n"


def _verdict(exit_code: object, suite: Mapping[str, Any], error: object) -> str:
    code = exit_code if exit_code in EXIT_MEANING else 2
    assert isinstance(code, int)
    lines = [
        f'<p id="verdict"><span class="verdict exit-{code}">exit {code}</span> {_text(EXIT_MEANING[code])}'
    ]
    if suite.get("complete") is False:
        lines.append(' <span class="muted">(the run did not complete)</span>')
    lines.append("</p>")
    if error:
        lines.append(f'<p id="run-error"><strong>run error:</strong> {_text(error)}</p>')
    return "".join(lines)


def _counts(summary: Mapping[str, Any]) -> str:
    items = [
        f'<li><button type="button" data-show-outcome="" id="count-cases">'
        f'<span class="n">{_text(summary.get("cases", 0))}</span>cases</button></li>'
    ]
    for outcome, key, label in OUTCOMES:
        items.append(
            f'<li><button type="button" data-show-outcome="{outcome}" id="count-{outcome}" '
            f'class="o-{outcome}"><span class="n">{_text(summary.get(key, 0))}</span>{_text(label)}'
            "</button></li>"
        )
    return f'<ul class="counts" aria-label="outcome counts">{"".join(items)}</ul>'


def _qualification(statement: Mapping[str, Any]) -> str:
    if not statement:
        return ""
    parts = ['<section id="qualification"><h2>Qualification statement</h2>']
    parts.append(f'<p class="statement">{_text(statement.get("text"))}</p>')
    groups = [g for g in _list(statement.get("groups")) if isinstance(g, Mapping)]
    if groups:
        parts.append(
            "<table><thead><tr><th>group</th><th>kind</th><th>verdict</th><th>requirements</th>"
            "<th>exercised</th><th>deviating</th><th>accepted (baseline)</th></tr></thead><tbody>"
        )
        for group in groups:
            verdict = str(group.get("verdict", ""))
            parts.append(
                f'<tr data-verdict="{_text(verdict)}"><td>{_text(group.get("name"))}</td>'
                f"<td>{_text(group.get('kind'))}</td><td>{_text(verdict)}</td>"
                f"<td>{_text(group.get('requirements'))}</td><td>{_text(group.get('exercised'))}</td>"
                f"<td>{_text(', '.join(map(str, _list(group.get('deviating')))))}</td>"
                f"<td>{_text(', '.join(map(str, _list(group.get('accepted')))))}</td></tr>"
            )
        parts.append("</tbody></table>")
    parts.append("</section>")
    return "".join(parts)


def _metadata(suite: Mapping[str, Any], target: Mapping[str, Any], baseline: Mapping[str, Any]) -> str:
    ports = f"control {target.get('control_port')}, monitoring {target.get('monitor_port')}"
    if target.get("stimulus_port") is not None:
        ports += f", stimulus {target.get('stimulus_port')}"
    duration = _number(suite.get("duration_s"))
    rows = [
        ("suite version", suite.get("version")),
        ("spec version", suite.get("spec_version")),
        ("profile", suite.get("profile")),
        ("seed", suite.get("seed")),
        ("started at", suite.get("started_at")),
        ("duration", f"{duration:.1f} s" if duration is not None else None),
        (
            "target",
            f"{target.get('host')} ({ports})" + (" — bundled emulator" if target.get("emulated") else ""),
        ),
        ("banner", target.get("banner")),
        ("firmware", target.get("firmware")),
        ("motion allowed", suite.get("allow_motion")),
        ("selection", suite.get("select") or "all cases"),
        ("baseline", suite.get("baseline") or "none"),
    ]
    if suite.get("interrupted"):
        rows.append(("interrupted", suite.get("interrupted_by") or "yes"))
    rows += [("warning", warning) for warning in _list(target.get("warnings"))]
    stale = [s for s in _list(baseline.get("stale")) if isinstance(s, Mapping)]
    rows += [
        ("stale baseline entry", f"{s.get('case')} / {s.get('requirement')}: {s.get('reason')}")
        for s in stale
    ]
    return f'<section id="metadata"><h2>Run</h2><table>{_rows(rows)}</table></section>'


def _excerpt(events: Sequence[Any]) -> str:
    lines = []
    for event in events:
        if not isinstance(event, Mapping):
            continue
        t = _number(event.get("t")) or 0.0
        arrow = {"tx": "→", "rx": "←"}.get(str(event.get("direction")), "·")
        what = event.get("text") or f"({event.get('direction')})"
        lines.append(f"{t:8.3f}s {event.get('channel', '')!s:<8} {arrow} {what}")
    return f'<pre class="excerpt">{_text(chr(10).join(lines))}</pre>' if lines else ""


def _deviations(cases: Sequence[Mapping[str, Any]]) -> str:
    deviating = [c for c in cases if _list(c.get("deviations")) and c.get("outcome") != "error"]
    parts = [f'<section id="deviations"><h2>Deviations ({len(deviating)} cases)</h2>']
    if not deviating:
        parts.append("<p>None.</p>")
    for case in deviating:
        expected_only = case.get("outcome") == "expected-deviation"
        parts.append(
            f'<article class="deviation{" expected" if expected_only else ""}" '
            f'data-case="{_text(case.get("id"))}">'
            f'<h3><span class="mono">{_text(case.get("id"))}</span> — {_text(case.get("title"))} '
            f'<span class="o-{_text(case.get("outcome"))}">({_text(case.get("outcome"))})</span></h3>'
        )
        if case.get("reason"):
            parts.append(f'<p class="muted">{_text(case.get("reason"))}</p>')
        for finding in _list(case.get("deviations")):
            if not isinstance(finding, Mapping):
                continue
            count = finding.get("count")
            known = " (expected: in the baseline)" if finding.get("expected_deviation") else ""
            rows = [
                ("requirement", f"{finding.get('requirement')}{known}"),
                ("section", finding.get("section")),
                ("expected", finding.get("expected")),
                ("observed", finding.get("observed")),
                ("why", finding.get("message")),
            ]
            if isinstance(count, int) and count > 1:
                rows.append(("repeated", f"×{count}, last observed: {finding.get('last_observed')}"))
            body = "".join(f"<dt>{_text(k)}</dt><dd>{_text(v)}</dd>" for k, v in rows)
            parts.append(f'<dl class="finding">{body}</dl>')
        excerpt = _excerpt(_list(case.get("excerpt")))
        if excerpt:
            parts.append(f"<details open><summary>transcript excerpt</summary>{excerpt}</details>")
        if case.get("transcript_file"):
            link = _text(case.get("transcript_file"))
            parts.append(f'<p>replayable transcript: <a class="transcript" href="{link}">{link}</a></p>')
        parts.append("</article>")
    parts.append("</section>")
    return "".join(parts)


def _not_judged(cases: Sequence[Mapping[str, Any]]) -> str:
    parts = []
    for outcome, label in (("blocked", "Blocked"), ("error", "Errors"), ("skipped", "Skipped")):
        reasons = Counter(str(c.get("reason") or "") for c in cases if c.get("outcome") == outcome)
        if not reasons:
            continue
        parts.append(f'<h3 id="reasons-{outcome}">{label} ({sum(reasons.values())} cases)</h3><table><tbody>')
        for reason, count in reasons.most_common():
            parts.append(f"<tr><td>{count}</td><td>{_text(reason)}</td></tr>")
        parts.append("</tbody></table>")
    if not parts:
        return ""
    return '<section id="not-judged"><h2>Not judged</h2>' + "".join(parts) + "</section>"


def _options(values: Iterable[str], everything: str) -> str:
    options = [f'<option value="">{_text(everything)}</option>']
    options += [f'<option value="{_text(v)}">{_text(v)}</option>' for v in values]
    return "".join(options)


def _requirement_table(cases: Sequence[Mapping[str, Any]]) -> str:
    rows: list[str] = []
    sections: set[str] = set()
    markers: set[str] = set()
    outcomes: set[str] = set()
    for case in cases:
        outcome = str(case.get("outcome", ""))
        case_markers = sorted(str(m) for m in _list(case.get("markers")))
        by_requirement = {
            str(d.get("requirement")): d for d in _list(case.get("deviations")) if isinstance(d, Mapping)
        }
        requirements = [str(r) for r in _list(case.get("requirements"))] or [str(case.get("id", ""))]
        requirements += [r for r in by_requirement if r not in requirements]
        for requirement in requirements:
            finding = by_requirement.get(requirement)
            section = (
                str(finding.get("section") or case.get("section", ""))
                if finding
                else str(case.get("section", ""))
            )
            sections.add(section)
            markers.update(case_markers)
            outcomes.add(outcome)
            detail = case.get("reason") or ""
            if finding is not None:
                detail = f"{finding.get('message', '')} (observed {finding.get('observed', '')})"
            rows.append(
                f'<tr data-outcome="{_text(outcome)}" data-section="{_text(section)}" '
                f'data-markers="{_text(" ".join(case_markers))}">'
                f'<td class="mono">{_text(requirement)}</td><td class="mono">{_text(case.get("id"))}</td>'
                f'<td>{_text(section)}</td><td class="o-{_text(outcome)}">{_text(outcome)}</td>'
                f"<td>{_text(' '.join(case_markers))}</td><td>{_text(case.get('title'))}</td>"
                f"<td>{_text(detail)}</td></tr>"
            )
    order = [o for o, _key, _label in OUTCOMES if o in outcomes] + sorted(
        outcomes - {o for o, *_ in OUTCOMES}
    )
    return (
        '<section id="requirements-section"><h2>Requirements</h2>'
        '<div class="filters">'
        f'<label>outcome<select id="filter-outcome">{_options(order, "any outcome")}</select></label>'
        f'<label>manual section<select id="filter-section">{_options(sorted(sections), "any section")}'
        "</select></label>"
        f'<label>marker<select id="filter-marker">{_options(sorted(markers), "any marker")}</select></label>'
        '<label>text<input id="filter-text" type="search" placeholder="id, title, reason…"></label>'
        f'<span><span id="rows-shown">{len(rows)}</span> of {len(rows)} rows</span></div>'
        '<table id="requirements"><thead><tr><th>requirement</th><th>case</th><th>section</th>'
        "<th>outcome</th><th>markers</th><th>title</th><th>detail</th></tr></thead>"
        f"<tbody>{''.join(rows)}</tbody></table></section>"
    )


def _bar(done: object, total: object) -> str:
    d, t = _number(done) or 0.0, _number(total) or 0.0
    width = 0.0 if t <= 0 else min(100.0, 100.0 * d / t)
    return f'<span class="bar"><span style="width:{width:.1f}%"></span></span>'


def _coverage(coverage: Mapping[str, Any]) -> str:
    if not coverage:
        return ""
    parts = [
        '<section id="coverage"><h2>Coverage</h2><table><thead><tr><th></th><th>seen</th>'
        "<th>total</th><th></th></tr></thead><tbody>"
    ]
    for key, seen_key, label in (
        ("requirements", "exercised", "requirements exercised"),
        ("commands", "exercised", "commands sent"),
        ("codes", "observed", "codes observed"),
        ("sequences", "exercised", "safety sequences run"),
    ):
        tally = _dict(coverage.get(key))
        parts.append(
            f'<tr id="coverage-{key}"><th scope=row>{label}</th><td>{_text(tally.get(seen_key))}</td>'
            f"<td>{_text(tally.get('total'))}</td>"
            f"<td>{_bar(tally.get(seen_key), tally.get('total'))}</td></tr>"
        )
    parts.append("</tbody></table>")
    requirements = _dict(coverage.get("requirements"))
    if requirements.get("percent_of_applicable") is not None:
        parts.append(
            f"<p>{_text(requirements.get('percent_of_applicable'))} % of the applicable requirements "
            f"exercised ({_text(requirements.get('not_applicable', 0))} apply to other robot models).</p>"
        )
    for key, group_key, seen_key, label in (
        ("codes", "by_table", "observed", "Codes by manual table"),
        ("commands", "by_category", "exercised", "Commands by category"),
    ):
        groups = _dict(_dict(coverage.get(key)).get(group_key))
        if not groups:
            continue
        parts.append(f'<h3>{label}</h3><table id="coverage-{group_key}"><tbody>')
        for name, tally in groups.items():
            tally = _dict(tally)
            parts.append(
                f"<tr><th scope=row>{_text(name)}</th><td>{_text(tally.get(seen_key))} of "
                f"{_text(tally.get('total'))}</td>"
                f"<td>{_bar(tally.get(seen_key), tally.get('total'))}</td></tr>"
            )
        parts.append("</tbody></table>")
    missing = _list(requirements.get("not_exercised_ids"))
    if missing:
        parts.append(f"<p>Not exercised: <span class=mono>{_text(', '.join(map(str, missing)))}</span></p>")
    parts.append("</section>")
    return "".join(parts)


def _ticks(top: float, count: int = 6) -> list[float]:
    """Round tick values from 0 to ``top``: steps of 1, 2 or 5 times a power of ten."""
    if not top > 0:
        return [0.0]
    raw = top / count
    power = 10 ** math.floor(math.log10(raw))
    step = next(m * power for m in (1, 2, 5, 10) if m * power >= raw)
    return [round(i * step, 9) for i in range(int(top / step) + 1)]


def _monitoring(monitoring: Mapping[str, Any]) -> str:
    points = [
        (float(p[0]), float(p[1]))
        for p in _list(monitoring.get("points"))
        if isinstance(p, list) and len(p) == 2 and all(_number(v) is not None for v in p)
    ]
    if not points:
        return (
            '<section id="monitoring"><h2>Monitoring period</h2>'
            "<p>No monitoring cycle was recorded.</p></section>"
        )
    period = _dict(monitoring.get("period_ms"))
    width, height, left, bottom, top, right = 900, 260, 56, 34, 12, 12
    t_max = max(t for t, _ms in points) or 1.0
    ms_max = max(ms for _t, ms in points)
    y_max = max(1.0, ms_max * 1.1)

    def x(t: float) -> float:
        return left + (width - left - right) * t / t_max

    def y(ms: float) -> float:
        return height - bottom - (height - bottom - top) * ms / y_max

    shapes = [
        f'<line class="axis" x1="{left}" y1="{height - bottom}" '
        f'x2="{width - right}" y2="{height - bottom}"/>',
        f'<line class="axis" x1="{left}" y1="{top}" x2="{left}" y2="{height - bottom}"/>',
    ]
    for value in _ticks(y_max):
        shapes.append(f'<text x="{left - 6}" y="{y(value) + 4:.1f}" text-anchor="end">{value:g}</text>')
    for t in _ticks(t_max):
        shapes.append(f'<text x="{x(t):.1f}" y="{height - bottom + 16}" text-anchor="middle">{t:g}</text>')
    shapes.append(f'<text x="{(width + left) / 2}" y="{height - 4}" text-anchor="middle">run time (s)</text>')
    shapes.append(
        f'<text x="14" y="{(height - bottom) / 2}" transform="rotate(-90 14 {(height - bottom) / 2})" '
        'text-anchor="middle">period (ms)</text>'
    )
    shapes += [f'<circle class="period" cx="{x(t):.1f}" cy="{y(ms):.1f}" r="1.6"/>' for t, ms in points]
    caption = (
        f"{_text(monitoring.get('cycles'))} cycles ([2230] timestamps); "
        f"period min {_text(period.get('min'))} ms, "
        f"median {_text(period.get('median'))} ms, max {_text(period.get('max'))} ms"
    )
    return (
        '<section id="monitoring"><h2>Monitoring period</h2>'
        f'<svg id="monitoring-period" role="img" aria-label="monitoring period over the run" '
        f'viewBox="0 0 {width} {height}" width="{width}" height="{height}">{"".join(shapes)}</svg>'
        f"<p>{caption}</p></section>"
    )


_LANES = (
    ("stimulus", "tx", "stimulus"),
    ("control", "tx", "control →"),
    ("control", "rx", "control ←"),
    ("monitor", "rx", "monitor ←"),
)


def _timeline(case: Mapping[str, Any]) -> str:
    events = [e for e in _list(case.get("timeline")) if isinstance(e, Mapping)]
    width, lane_h, left, right = 900, 26, 90, 16
    height = lane_h * len(_LANES) + 28
    t_max = max([_number(e.get("t")) or 0.0 for e in events] + [0.001])
    shapes = []
    for index, (_channel, _direction, label) in enumerate(_LANES):
        y = 14 + lane_h * index + lane_h / 2
        shapes.append(f'<text x="4" y="{y + 4}">{_text(label)}</text>')
        shapes.append(f'<line class="lane" x1="{left}" y1="{y}" x2="{width - right}" y2="{y}"/>')
    for event in events:
        t = _number(event.get("t")) or 0.0
        channel, direction = str(event.get("channel")), str(event.get("direction"))
        lane = next(
            (
                i
                for i, (c, d, _l) in enumerate(_LANES)
                if c == channel and (d == direction or channel == "stimulus")
            ),
            None,
        )
        if lane is None:
            lane = next((i for i, (c, _d, _l) in enumerate(_LANES) if c == channel), None)
            if lane is None:
                continue
            kind = "ev-conn"
        else:
            kind = "ev-stimulus" if channel == "stimulus" else f"ev-{direction}"
        x = left + (width - left - right) * t / t_max
        y = 14 + lane_h * lane + lane_h / 2
        label = f"{t:.3f} s {channel} {direction} {event.get('text') or ''}"
        shapes.append(
            f'<circle class="{kind}" cx="{x:.1f}" cy="{y}" r="4"><title>{_text(label)}</title></circle>'
        )
    shapes.append(f'<text x="{left}" y="{height - 2}">0 s</text>')
    shapes.append(f'<text x="{width - right}" y="{height - 2}" text-anchor="end">{t_max:.2f} s</text>')
    return (
        f'<article class="timeline" data-case="{_text(case.get("id"))}">'
        f'<h3><span class="mono">{_text(case.get("id"))}</span> — {_text(case.get("title"))} '
        f'<span class="o-{_text(case.get("outcome"))}">({_text(case.get("outcome"))})</span></h3>'
        f'<svg role="img" aria-label="timeline of {_text(case.get("id"))}" viewBox="0 0 {width} {height}" '
        f'width="{width}" height="{height}">{"".join(shapes)}</svg>'
        f"<details><summary>{len(events)} events</summary>{_excerpt(events)}</details></article>"
    )


def _timelines(cases: Sequence[Mapping[str, Any]]) -> str:
    sequences = [c for c in cases if "timeline" in c]
    if not sequences:
        return ""
    return (
        '<section id="timelines"><h2>Safety sequences</h2>'
        '<p class="muted">Each dot is one message or stimulus (hover for its text); the periodic '
        "monitoring stream is left out.</p>" + "".join(_timeline(case) for case in sequences) + "</section>"
    )
