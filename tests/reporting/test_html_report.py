"""report.html as a person sees it, in a real headless Chromium: counts, a deviation's details, the
table's filters, the pictures, and endpoint markup that shows as text and never runs."""

from __future__ import annotations

import json
import re
from pathlib import Path
from typing import Any

import pytest
from cli_process import meca_conformance

from .conftest import HOSTILE


def _report(report_dir: Path) -> dict[str, Any]:
    document: dict[str, Any] = json.loads((report_dir / "report.json").read_text(encoding="utf-8"))
    return document


@pytest.fixture
def page(browser: Any, hostile_run: Path) -> Any:
    context = browser.new_context(offline=True)  # the page must need nothing from the network
    page = context.new_page()
    requests: list[str] = []
    page.on("request", lambda request: requests.append(request.url))
    page.goto((hostile_run / "report.html").as_uri())
    page.requests = requests
    yield page
    context.close()


def test_the_page_shows_every_outcome_count_and_the_exit_status_of_the_run(
    page: Any, hostile_run: Path
) -> None:
    summary = _report(hostile_run)["summary"]
    assert summary["deviations"] > 0 and summary["blocked"] > 0
    for outcome, key in (("deviation", "deviations"), ("blocked", "blocked"), ("passed", "passed"),
                         ("error", "errors"), ("skipped", "skipped")):  # fmt: skip
        assert page.locator(f"#count-{outcome} .n").inner_text() == str(summary[key])
    assert page.locator("#count-cases .n").inner_text() == str(summary["cases"])
    assert page.locator("#verdict").inner_text().startswith("exit 1")


def test_a_deviation_shows_expected_and_observed_its_excerpt_and_a_link_to_its_transcript(
    page: Any, hostile_run: Path
) -> None:
    case = next(c for c in _report(hostile_run)["cases"] if c["id"] == "CMD-GetStatusRobot")
    finding = case["deviations"][0]
    article = page.locator('article.deviation[data-case="CMD-GetStatusRobot"]')
    text = article.inner_text()
    assert finding["requirement"] in text and finding["expected"] in text and finding["observed"] in text
    assert "GetStatusRobot" in article.locator("pre.excerpt").inner_text()  # the command, in the excerpt
    link = article.locator("a.transcript")
    assert link.get_attribute("href") == case["transcript_file"]
    assert (hostile_run / case["transcript_file"]).is_file()  # the relative link leads to the transcript


def test_the_outcome_filter_leaves_only_the_rows_of_that_outcome_and_says_how_many(
    page: Any, hostile_run: Path
) -> None:
    blocked = [c for c in _report(hostile_run)["cases"] if c["outcome"] == "blocked"]
    expected_rows = sum(len(c["requirements"]) for c in blocked)
    rows = page.locator("#requirements tbody tr")
    assert rows.count() > expected_rows
    page.select_option("#filter-outcome", "blocked")
    visible = page.locator("#requirements tbody tr:visible")
    assert visible.count() == expected_rows
    assert set(visible.locator("td:nth-child(4)").all_inner_texts()) == {"blocked"}
    assert page.locator("#rows-shown").inner_text() == str(expected_rows)
    page.select_option("#filter-outcome", "")
    assert page.locator("#requirements tbody tr:visible").count() == rows.count()


def test_the_section_and_marker_filters_combine(page: Any, hostile_run: Path) -> None:
    cases = _report(hostile_run)["cases"]
    section = next(c["section"] for c in cases if c["id"] == "CMD-GetStatusRobot")
    page.select_option("#filter-section", section)
    sections = page.locator("#requirements tbody tr:visible td:nth-child(3)").all_inner_texts()
    assert sections and set(sections) == {section}
    page.select_option("#filter-section", "")
    page.select_option("#filter-marker", "safety")
    markers = page.locator("#requirements tbody tr:visible td:nth-child(5)").all_inner_texts()
    assert markers and all("safety" in m.split() for m in markers)


def test_clicking_a_count_filters_the_table_by_that_outcome(page: Any) -> None:
    page.click("#count-deviation")
    outcomes = set(page.locator("#requirements tbody tr:visible td:nth-child(4)").all_inner_texts())
    assert outcomes == {"deviation"}


def test_endpoint_markup_is_shown_as_text_and_never_runs(page: Any, hostile_run: Path) -> None:
    assert HOSTILE in (_report(hostile_run)["target"]["banner"] or "")
    assert page.evaluate("typeof window.__pwned") == "undefined"
    assert page.evaluate("document.scripts.length") == 1  # the page's own filter script only
    banner = page.locator("#meta-banner td").inner_text()
    assert HOSTILE in banner  # shown, literally, as a person can read it
    assert HOSTILE in page.locator('article.deviation[data-case="CMD-GetStatusRobot"]').inner_text()


def test_the_page_loads_nothing_but_itself(page: Any, hostile_run: Path) -> None:
    assert page.requests == [(hostile_run / "report.html").as_uri()]
    source = (hostile_run / "report.html").read_text(encoding="utf-8")
    assert "http://" not in source and "https://" not in source


def test_the_monitoring_period_and_each_safety_sequence_are_drawn(
    browser: Any, clean_sequences_run: Path
) -> None:
    report = _report(clean_sequences_run)
    monitoring = report["monitoring"]
    assert monitoring["cycles"] > 10 and 10 < monitoring["period_ms"]["median"] < 20  # 15 ms by default
    page = browser.new_page()
    page.goto((clean_sequences_run / "report.html").as_uri())
    assert page.locator("#monitoring-period circle.period").count() == len(monitoring["points"])
    estop = next(c for c in report["cases"] if c["id"] == "SEQ-ESTOP")
    assert any(e["channel"] == "stimulus" for e in estop["timeline"])
    timeline = page.locator('article.timeline[data-case="SEQ-ESTOP"]')
    assert timeline.locator("svg circle").count() == len(estop["timeline"])
    assert timeline.locator("svg").is_visible()
    page.close()


def test_report_html_rebuilds_the_same_page_from_report_json_alone(hostile_run: Path, tmp_path: Path) -> None:
    out = tmp_path / "again.html"
    done = meca_conformance("report", str(hostile_run / "report.json"), "--html", str(out), cwd=tmp_path)
    assert done.returncode == 0, done.stderr

    def without_nonce(text: str) -> str:  # the script's nonce is new on every page
        return re.sub(r'nonce(-|=")[A-Za-z0-9_-]+', "nonce", text)

    assert without_nonce(out.read_text(encoding="utf-8")) == without_nonce(
        (hostile_run / "report.html").read_text(encoding="utf-8")
    )


def test_report_html_of_a_file_that_is_no_report_is_one_line_and_exit_2(tmp_path: Path) -> None:
    (tmp_path / "x.json").write_text('{"cases": 3}', encoding="utf-8")
    done = meca_conformance("report", str(tmp_path / "x.json"), cwd=tmp_path)
    assert done.returncode == 2
    assert done.stderr.count("\n") == 1 and "is not a meca-conformance report.json" in done.stderr


def test_no_endpoint_text_reaches_the_page_source_unescaped(hostile_run: Path) -> None:
    source = (hostile_run / "report.html").read_text(encoding="utf-8")
    assert "window.__pwned" in source  # the text is there …
    assert "<script>window" not in source  # … but never as markup


def test_the_qualification_statement_names_firmware_versions_and_the_groups_that_do_not_conform(
    page: Any, hostile_run: Path
) -> None:
    statement = _report(hostile_run)["qualification"]
    assert "§3.2.2" in statement["does_not_conform"]  # [2007] with one field too many (§3.2.2)
    group = next(g for g in statement["groups"] if g["name"] == "§3.2.2")
    assert "CODE-2007" in group["deviating"] and group["verdict"] == "does not conform"
    shown = page.locator("#qualification .statement").inner_text()
    assert shown == statement["text"]
    assert (
        "firmware 11.1.4" in shown
        and "meca-conformance 0.1.0, specs 1.0.0" in shown
        and "no baseline" in shown
    )
    assert page.locator('#qualification tr[data-verdict="does not conform"]').count() == len(
        statement["does_not_conform"]
    )


def test_a_group_whose_requirements_all_passed_conforms(clean_sequences_run: Path) -> None:
    statement = _report(clean_sequences_run)["qualification"]
    assert statement["does_not_conform"] == []
    conforming = [g for g in statement["groups"] if g["verdict"] == "conforms"]
    assert conforming and all(g["exercised"] == g["requirements"] and not g["deviating"] for g in conforming)
    assert "§3.3.3" in statement["conforms"]  # both sequences of §3.3.3 (E-Stop, P-Stop 1) ran and passed
