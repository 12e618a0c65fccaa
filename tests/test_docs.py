"""README.md and docs/*.md stay true: every command block runs, every relative link resolves.

Command blocks are fenced ``console`` blocks (each line a command after ``$ ``, or the
continuation of one: heredoc bodies, lines after a trailing backslash; no output lines)
and fenced ``python`` blocks (a script). Each runs from the repository root with this
interpreter's ``bin`` folder first on ``PATH``, ``results/`` redirected to a temporary
folder and ``set -euo pipefail``. The blocks of one page run in order in one test (a
later block may use what an earlier one wrote). An HTML comment on the line before a
block sets how it is run:

* none: the fast tier (``make test-fast``; a few seconds each);
* ``<!-- docs-test: slow -->``: the slow tier only (whole runs);
* ``<!-- docs-test: skip (why) -->``: never run (host-shell setup, a cluster, another
  machine), with the reason in the comment;
* ``... expect "TEXT"`` (with either tier): the block's output must contain TEXT.

Links: every ``[text](target)`` and ``![alt](target)`` of those pages whose target is
relative must name a file or folder of the repository, and an ``#anchor`` into a
Markdown page must be one of its headings (GitHub's heading slugs).
"""

from __future__ import annotations

import os
import re
import subprocess
import sys
from dataclasses import dataclass, field
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PAGES = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]
FENCE = re.compile(r"(?:^<!--\s*docs-test:(?P<mark>[^>]*)-->\n)?^```(?P<lang>[\w-]*)[^\n]*\n"
                   r"(?P<body>.*?)^```\s*$", re.M | re.S)
LINK = re.compile(r"!?\[[^\]]*\]\(([^)\s]+)(?:\s+\"[^\"]*\")?\)")


@dataclass
class Block:
    page: Path
    line: int
    lang: str
    body: str
    tier: str = "fast"
    expect: list[str] = field(default_factory=list)

    def script(self, results: Path) -> list[str]:
        """The command line that runs the block, ``results/`` pointing at ``results``."""
        text = re.sub(r"(?<![\w./-])results/", f"{results}/", self.body)
        if self.lang == "python":
            return [sys.executable, "-c", text]
        lines = [ln[2:] if ln.startswith("$ ") else ln for ln in text.splitlines()]
        return ["bash", "-c", "set -euo pipefail\n" + "\n".join(lines)]


def blocks(page: Path) -> list[Block]:
    """The command blocks of ``page`` (console and python fences), with their marks."""
    text = page.read_text(encoding="utf-8")
    out = []
    for m in FENCE.finditer(text):
        if m["lang"] not in ("console", "python"):
            continue
        b = Block(page, text[:m.start()].count("\n") + 1, m["lang"], m["body"])
        mark = (m["mark"] or "").strip()
        if mark.startswith("skip"):
            b.tier = "skip"
        elif mark.startswith("slow"):
            b.tier = "slow"
        b.expect = re.findall(r'expect "([^"]+)"', mark)
        if b.lang == "console":
            bad = [ln for ln in b.body.splitlines() if ln and not ln.startswith("$ ")
                   and not _continues(b.body, ln)]
            assert not bad, f"{page.name}:{b.line}: output lines in a console block: {bad}"
        out.append(b)
    return out


def _continues(body: str, line: str) -> bool:
    """Whether ``line`` continues a command (heredoc body, backslash continuation)."""
    before = body.split(line + "\n", 1)[0].splitlines() if line + "\n" in body else []
    heredoc = None
    for ln in before:
        if heredoc and ln.strip() == heredoc:
            heredoc = None
        elif not heredoc and (m := re.search(r"<<-?'?(\w+)'?", ln)):
            heredoc = m.group(1)
    return heredoc is not None or bool(before and before[-1].endswith("\\"))


def _run_page(page: Path, tiers: tuple[str, ...], tmp_path: Path) -> None:
    todo = [b for b in blocks(page) if b.tier in tiers]
    if not todo:
        return
    if any("build/" in b.body for b in todo):
        from wmr_fmi_tools.host import ensure_built

        ensure_built()
    results = tmp_path / "results"
    results.mkdir()
    env = {**os.environ, "MPLBACKEND": "Agg",
           "PATH": f"{Path(sys.executable).parent}{os.pathsep}{os.environ['PATH']}"}
    for b in todo:
        p = subprocess.run(b.script(results), cwd=ROOT, env=env, capture_output=True,
                           text=True, timeout=900)
        where = f"{page.relative_to(ROOT)} line {b.line}"
        assert p.returncode == 0, f"{where}: exit {p.returncode}\n{b.body}\n{p.stdout}\n{p.stderr}"
        for text in b.expect:
            assert text in p.stdout + p.stderr, f"{where}: no {text!r} in\n{p.stdout}{p.stderr}"


def _ids(pages):
    return [str(p.relative_to(ROOT)) for p in pages]


@pytest.mark.parametrize("page", PAGES, ids=_ids(PAGES))
def test_fast_command_blocks_run(page, tmp_path):
    _run_page(page, ("fast",), tmp_path)


SLOW_PAGES = [p for p in PAGES if any(b.tier == "slow" for b in blocks(p))]


@pytest.mark.slow
@pytest.mark.parametrize("page", SLOW_PAGES, ids=_ids(SLOW_PAGES))
def test_every_command_block_runs(page, tmp_path):
    _run_page(page, ("fast", "slow"), tmp_path)


# ---------------------------------------------------------------------- links
def slug(heading: str) -> str:
    """GitHub's anchor of a Markdown heading."""
    s = re.sub(r"[`*_]|\[([^\]]*)\]\([^)]*\)", r"\1", heading.strip().lower())
    return re.sub(r"[^\w\- ]", "", s).replace(" ", "-")


def anchors(page: Path) -> set[str]:
    text = re.sub(r"^```.*?^```", "", page.read_text(encoding="utf-8"), flags=re.M | re.S)
    return {slug(h) for h in re.findall(r"^#+\s+(.*)$", text, flags=re.M)}


def relative_links(page: Path) -> list[str]:
    text = re.sub(r"^```.*?^```", "", page.read_text(encoding="utf-8"), flags=re.M | re.S)
    text = re.sub(r"`[^`\n]*`", "", text)
    return [t for t in LINK.findall(text) if not re.match(r"[a-z]+:", t)]


LINKED = PAGES + sorted((ROOT / "fmus").glob("*/README.md")) + [ROOT / "fmus" / "README.md"]


@pytest.mark.parametrize("page", LINKED, ids=_ids(LINKED))
def test_relative_links_and_images_resolve(page):
    problems = []
    for target in relative_links(page):
        path, _, anchor = target.partition("#")
        dest = (page.parent / path).resolve() if path else page
        if not dest.exists():
            problems.append(f"{target}: no such file")
        elif anchor and dest.suffix == ".md" and anchor not in anchors(dest):
            problems.append(f"{target}: no heading #{anchor} in {dest.name}")
    assert not problems, f"{page.relative_to(ROOT)}:\n" + "\n".join(problems)


def test_every_page_is_reached_from_the_readme():
    """Each page of docs/ is linked from README.md (a page nobody finds is not documentation)."""
    linked = {(ROOT / t.partition("#")[0]).resolve() for t in relative_links(ROOT / "README.md")}
    missing = [p.name for p in PAGES[1:] if p.resolve() not in linked]
    assert not missing, f"README.md does not link {missing}"


def test_the_block_marks_are_read(tmp_path):
    """The parser sees the marks: a planted page with one block of each kind."""
    page = tmp_path / "plant.md"
    page.write_text("<!-- docs-test: slow expect \"ok\" -->\n```console\n$ echo ok\n```\n\n"
                    "<!-- docs-test: skip (a cluster) -->\n```console\n$ dask scheduler\n```\n"
                    "\n```python\nprint(1)\n```\n\n```toml\nx = 1\n```\n", encoding="utf-8")
    got = [(b.lang, b.tier, b.expect) for b in blocks(page)]
    assert got == [("console", "slow", ["ok"]), ("console", "skip", []), ("python", "fast", [])]


def test_a_broken_link_is_found(tmp_path):
    page = tmp_path / "p.md"
    page.write_text("# Head\n[a](p.md#head) [b](missing.md) ![c](p.md#nope)\n", encoding="utf-8")
    assert relative_links(page) == ["p.md#head", "missing.md", "p.md#nope"]
    assert anchors(page) == {"head"}
    assert slug("The systems in other tools (libcosim, Ecos)") == \
        "the-systems-in-other-tools-libcosim-ecos"


# ---------------------------------------------------------------------- the bench page
def test_a_bench_rewrites_only_its_own_table(tmp_path, monkeypatch):
    """bench/report.py replaces its section of the page in place and keeps the rest:
    one current table per benchmark, with date, machine and load in its heading."""
    from bench import report

    page = tmp_path / "performance.md"
    page.write_text("# Performance\n\nintro\n", encoding="utf-8")
    monkeypatch.setattr(report, "OUT", tmp_path / "out")
    run = {"r1": {"ratio_to_master_direct": 1.25, "s": [2.5, 2.0]}}
    report.write("container", run, page)
    report.write("container", {"r1": {"ratio_to_master_direct": 1.5, "s": [3.0]}}, page)
    text = page.read_text(encoding="utf-8")
    assert text.startswith("# Performance\n\nintro\n")
    assert text.count("<!-- bench:container -->") == 1 and "1.25" not in text
    row = "| r1: wall time / our master's direct exchange (fastest runs) | 1.50 (runs: 3.00 s) |"
    assert row in text
    assert "load average" in text and "cores" in text
    assert (tmp_path / "out" / "container.meta.json").exists()


def test_the_performance_page_holds_only_bench_tables():
    """Every table on docs/performance.md sits inside a bench's section (no hand-made
    figures), and every section names a known bench."""
    from bench import report

    text = (ROOT / "docs" / "performance.md").read_text(encoding="utf-8")
    outside = re.sub(r"<!-- bench:(\w+) -->.*?<!-- /bench:\1 -->", "", text, flags=re.S)
    assert "| quantity |" not in outside
    assert set(re.findall(r"<!-- bench:(\w+) -->", text)) <= set(report.BENCHES)


# ---------------------------------------------------------------------- no diary
#: what a page of a finished product does not hold: measurement history, issue numbers,
#: times of day, machine-load anecdotes (a bench table's heading states its load)
DIARY = [r"\bissue\s*#?\d*\b", r"\bload average\b", r"\bUTC\b", r"\bwas\b[^.|]*\bbefore\b",
         r"\b\d{1,2}:\d{2}\b", r"\bthis round\b", r"\bmain [0-9a-f]{7}\b"]


def test_the_readme_is_short_and_has_its_parts():
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    assert len(text.splitlines()) <= 200
    for heading in ("## Two commands", "## Five worked examples", "## The FMUs", "## Results",
                    "## Documentation", "## Troubleshooting"):
        assert heading in text, heading
    assert len(blocks(ROOT / "README.md")) >= 6  # the two commands + five examples (+ env)
    assert text.count("![") == 1  # one picture


@pytest.mark.parametrize("page", PAGES, ids=_ids(PAGES))
def test_no_diary_in_the_pages(page):
    text = page.read_text(encoding="utf-8")
    text = re.sub(r"<!-- bench:(\w+) -->.*?<!-- /bench:\1 -->", "", text, flags=re.S)
    text = re.sub(r"^```.*?^```", "", text, flags=re.M | re.S)
    found = [m.group(0) for pat in DIARY for m in re.finditer(pat, text, flags=re.I)]
    assert not found, f"{page.relative_to(ROOT)}: {found}"


def test_every_fmu_is_in_the_readme_table():
    from wmr_fmi_tools.docs import NAMES, SUMMARY

    text = (ROOT / "README.md").read_text(encoding="utf-8")
    missing = [n for n in NAMES
               if f"| [{n}](fmus/{n}/README.md) | {SUMMARY[n]} |" not in text]
    assert not missing, f"README's table of FMUs lacks (or words differently) {missing}"
