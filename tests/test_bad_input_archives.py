"""Broken and hostile SSP archives, SSD files and FMUs: a clear error, nothing written outside.

Each case builds one bad input from a good two-instance SSP of the fault FMU
(``badinput_fixtures``), runs ``wmr-cosim run`` on it in a sandbox and asserts
(``badinput_fixtures.harness.check_cli``): exit status 2 (invalid input, found
before the run), one ``error:`` line naming the user's file and the culprit,
no traceback, nothing written outside the output and temp folders, no
temporary folder left, and the error never names the temporary extraction
folder instead of the user's file.
"""

from __future__ import annotations

import stat
import zipfile
from collections.abc import Callable
from pathlib import Path

import pytest
from badinput_fixtures.harness import (
    Box,
    check_cli,
    rezip,
    write_fault_ssp,
    zip_bytes,
)

from cosim.cli import main


@pytest.fixture(scope="module")
def base_ssp(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """The good archive (A.b = 1, A.mode = 0 as an Integer binding)."""
    return write_fault_ssp(tmp_path_factory.mktemp("base") / "good.ssp", a={"mode": 0})


def _ssd_edit(old: str, new: str, after: str = "") -> Callable[[Box, Path], Path]:
    """Replace the first ``old`` (after the first ``after``, if given) in the SSD."""
    def make(box: Box, base: Path) -> Path:
        def edit(text: str) -> str:
            start = text.index(after) if after else 0
            assert old in text[start:], old
            return text[:start] + text[start:].replace(old, new, 1)

        return rezip(base, box.inp / "bad.ssp", ssd=edit)

    return make


def _link(name: str, target: bytes) -> zipfile.ZipInfo:
    info = zipfile.ZipInfo(name)
    info.create_system = 3
    info.external_attr = (stat.S_IFLNK | 0o777) << 16
    return info


def _text_ssp(box: Box, base: Path) -> Path:
    p = box.inp / "bad.ssp"
    p.write_text("this is not an archive\n")
    return p


def _empty_ssp(box: Box, base: Path) -> Path:
    p = box.inp / "bad.ssp"
    p.write_bytes(b"")
    return p


def _truncated(box: Box, base: Path) -> Path:
    p = box.inp / "bad.ssp"
    p.write_bytes(base.read_bytes()[: base.stat().st_size // 2])
    return p


def _bad_crc(box: Box, base: Path) -> Path:
    p = box.inp / "bad.ssp"
    with zipfile.ZipFile(base) as zin, zipfile.ZipFile(p, "w", zipfile.ZIP_STORED) as zout:
        for n in zin.namelist():
            zout.writestr(n, zin.read(n))
    data = bytearray(p.read_bytes())
    k = data.index(b"<ssd:System ")  # stored: the SSD text is in the archive as is
    data[k + 1] ^= 0x20
    p.write_bytes(bytes(data))
    return p


def _adder(*entries: tuple[zipfile.ZipInfo | str, bytes]) -> Callable[[Box, Path], Path]:
    return lambda box, base: rezip(base, box.inp / "bad.ssp", add=entries)


def _absolute_entry(box: Box, base: Path) -> Path:
    return rezip(base, box.inp / "bad.ssp", add=[(str(box.root / "abs-escape.txt"), b"x")])


def _bomb(box: Box, base: Path) -> Path:
    return rezip(base, box.inp / "bad.ssp", add=[("resources/bomb.bin", bytes(8 * 1024**2))])


def _many(box: Box, base: Path) -> Path:
    return rezip(base, box.inp / "bad.ssp", add=[(f"junk/{i}", b"") for i in range(10_001)])


def _no_ssd(box: Box, base: Path) -> Path:
    return rezip(base, box.inp / "bad.ssp", drop=["SystemStructure.ssd"])


def _inner_fmu(edit: Callable[[dict[str, bytes]], bytes]) -> Callable[[Box, Path], Path]:
    """Replace the archive's FMU by ``edit(entries of the FMU)``."""
    def make(box: Box, base: Path) -> Path:
        name = "resources/BadInputFault.fmu"
        with zipfile.ZipFile(base) as z:
            with zipfile.ZipFile(z.open(name)) as f:
                entries = {n: f.read(n) for n in f.namelist()}
        return rezip(base, box.inp / "bad.ssp", drop=[name], add=[(name, edit(entries))])

    return make


def _md(old: bytes, new: bytes) -> Callable[[dict[str, bytes]], bytes]:
    def edit(entries: dict[str, bytes]) -> bytes:
        md = entries["modelDescription.xml"]
        assert old in md
        return zip_bytes({**entries, "modelDescription.xml": md.replace(old, new, 1)})

    return edit


_CONN = '<ssd:Connection startElement="A" startConnector="y" endElement="B" endConnector="u" />'
_COMP_B = '<ssd:Component name="B" type="application/x-fmu-sharedlibrary" ' \
          'source="resources/BadInputFault.fmu">'
_BINDING_B = '<ssd:ParameterBinding>\n            <ssd:ParameterValues>\n' \
             '              <ssv:ParameterSet version="1.0" name="default">'

# (id, make input, culprits named in the error line)
CASES = [
    ("missing-file", lambda box, base: box.inp / "nosuch.ssp", ["nosuch.ssp", "does not exist"]),
    ("text-as-ssp", _text_ssp, ["bad.ssp", "not a zip"]),
    ("empty-ssp", _empty_ssp, ["bad.ssp", "not a zip"]),
    ("truncated-zip", _truncated, ["bad.ssp", "not a zip"]),
    ("bad-crc", _bad_crc, ["bad.ssp", "SystemStructure.ssd", "corrupt"]),
    ("symlink-file", _adder((_link("resources/passwd", b""), b"/etc/passwd")),
     ["bad.ssp", "resources/passwd", "link"]),
    ("symlink-folder", _adder((_link("resources/up", b""), b"../../..")),
     ["bad.ssp", "resources/up", "link"]),
    ("dotdot-entry", _adder(("../../escaped.txt", b"gotcha")),
     ["bad.ssp", "../../escaped.txt", "climbs out"]),
    ("absolute-entry", _absolute_entry, ["bad.ssp", "abs-escape.txt", "absolute"]),
    ("zip-bomb", _bomb, ["bad.ssp", "resources/bomb.bin", "expands"]),
    ("too-many-entries", _many, ["bad.ssp", "10003 entries", "limit 10000"]),
    ("no-ssd", _no_ssd, ["bad.ssp", "no SystemStructure.ssd"]),
    ("ssd-not-xml", _ssd_edit("<ssd:System ", "<ssd:System <<"),
     ["bad.ssp (SystemStructure.ssd)", "not well-formed"]),
    ("ssd-wrong-root", lambda box, base: rezip(
        base, box.inp / "bad.ssp", ssd=lambda t: "<notssd/>"), ["bad.ssp", "root element"]),
    ("ssd-no-system", lambda box, base: rezip(base, box.inp / "bad.ssp", ssd=lambda t: t[
        :t.index("  <ssd:System ")] + t[t.index("</ssd:System>") + 14:]),
     ["bad.ssp", "no ssd:System"]),
    ("ssd-nested-system", _ssd_edit("<ssd:Elements>", '<ssd:Elements><ssd:System name="x"/>'),
     ["bad.ssp", "nested"]),
    ("stop-time-text", _ssd_edit('stopTime="1.0"', 'stopTime="abc"'),
     ["bad.ssp", "stopTime", "'abc'", "not a number"]),
    ("stop-time-inf", _ssd_edit('stopTime="1.0"', 'stopTime="inf"'),
     ["bad.ssp", "stopTime", "not finite"]),
    ("stop-before-start", _ssd_edit('stopTime="1.0"', 'stopTime="-1.0"'),
     ["bad.ssp", "stopTime", "not after"]),
    ("base-step-text", _ssd_edit('baseStepSize="0.1"', 'baseStepSize="x"'),
     ["bad.ssp", "baseStepSize", "'x'"]),
    ("step-negative", _ssd_edit('stepSize="0.1" />', 'stepSize="-0.1" />'),
     ["bad.ssp", "step size", "> 0"]),
    ("real-value-text", _ssd_edit('<ssv:Real value="1.0" />', '<ssv:Real value="abc" />'),
     ["bad.ssp", "component 'A'", "parameter 'b'", "'abc'"]),
    ("integer-value-float", _ssd_edit('<ssv:Integer value="0" />',
                                      '<ssv:Integer value="1.5" />'),
     ["bad.ssp", "parameter 'mode'", "not an integer"]),
    ("boolean-value-text", _ssd_edit('<ssv:Integer value="0" />',
                                     '<ssv:Boolean value="maybe" />'),
     ["bad.ssp", "parameter 'mode'", "Boolean"]),
    ("connection-no-end-connector", _ssd_edit(' endConnector="u"', ""),
     ["bad.ssp", "A.y -> B.?", "lacks the attribute(s) endConnector"]),
    ("connection-factor-text", _ssd_edit(
        _CONN, _CONN[:-3] + '><ssc:LinearTransformation factor="abc"/></ssd:Connection>'),
     ["bad.ssp", "A.y -> B.u", "factor", "'abc'"]),
    ("connection-unknown-variable", _ssd_edit('endConnector="u"', 'endConnector="nope"'),
     ["A.y -> B.nope", "no variable 'nope'"]),
    ("connection-unknown-instance", _ssd_edit('endElement="B"', 'endElement="C"'),
     ["A.y -> C.u", "no instance named 'C'"]),
    ("connection-driven-twice", _ssd_edit(_CONN, _CONN + _CONN.replace(
        'startElement="A"', 'startElement="B"')), ["B.u", "driven by"]),
    ("source-climbs-out", _ssd_edit('source="resources/BadInputFault.fmu"',
                                    'source="../../in/x.fmu"'),
     ["bad.ssp", "component 'A'", "climbs out"]),
    ("source-missing", _ssd_edit('source="resources/BadInputFault.fmu"',
                                 'source="resources/Nothing.fmu"'),
     ["bad.ssp", "component 'A'", "resources/Nothing.fmu"]),
    ("source-not-fmu-type", _ssd_edit('type="application/x-fmu-sharedlibrary"',
                                      'type="text/plain"'), ["bad.ssp", "is not an FMU"]),
    ("duplicate-component", _ssd_edit('<ssd:Component name="B"', '<ssd:Component name="A"'),
     ["bad.ssp", "two components are named 'A'"]),
    ("ssv-climbs-out", _ssd_edit(_BINDING_B, '<ssd:ParameterBinding source="../../x.ssv">'
                                             '\n<ssd:ParameterValues>\n<ssv:ParameterSet>',
                                 _COMP_B),
     ["bad.ssp", "component 'B'", "climbs out"]),
    ("ssv-missing", _ssd_edit(_BINDING_B, '<ssd:ParameterBinding source="B.ssv">'
                                          '\n<ssd:ParameterValues>\n<ssv:ParameterSet>', _COMP_B),
     ["bad.ssp", "component 'B'", "'B.ssv' not found"]),
    ("fmu-not-a-zip", _inner_fmu(lambda entries: b"not a zip"),
     ["bad.ssp", "component 'A'", "resources/BadInputFault.fmu", "not a zip"]),
    ("fmu-no-fmi-version", _inner_fmu(_md(b'fmiVersion="2.0"', b"")),
     ["bad.ssp", "component 'A'", "fmiVersion"]),
    ("fmu-fmi1", _inner_fmu(_md(b'fmiVersion="2.0"', b'fmiVersion="1.0"')),
     ["bad.ssp", "component 'A'", "FMI version 1.0"]),
    ("fmu-fmi3-with-fmi2-variables", _inner_fmu(_md(
        b'fmiVersion="2.0"', b'fmiVersion="3.0" instantiationToken="{0-1}"')),
     ["bad.ssp", "component 'A'", "modelDescription.xml is invalid"]),
    ("fmu-no-model-description", _inner_fmu(
        lambda e: zip_bytes({n: d for n, d in e.items() if n != "modelDescription.xml"})),
     ["bad.ssp", "component 'A'", "no modelDescription.xml"]),
    ("fmu-model-description-not-xml", _inner_fmu(
        lambda e: zip_bytes({**e, "modelDescription.xml": b"<fmiModelDescription"})),
     ["bad.ssp", "component 'A'", "not readable XML"]),
]


@pytest.mark.parametrize("make, culprits", [c[1:] for c in CASES], ids=[c[0] for c in CASES])
def test_bad_archive(box: Box, base_ssp: Path, capsys: pytest.CaptureFixture, make, culprits):
    target = make(box, base_ssp)
    res = check_cli(box, capsys, main, ["run", target, "--out", box.out, "--no-progress"], 2,
                    *culprits)
    assert str(box.tmp) not in res.err, "the error names the extraction folder"
    assert not (box.out / "results.csv").exists()  # refused before the run


def test_good_archive_runs_and_leaves_no_temp(box: Box, base_ssp: Path,
                                              capsys: pytest.CaptureFixture):
    """The control: the unmodified archive runs (rc 0) under the same checks."""
    res = check_cli(box, capsys, main, ["run", base_ssp, "--out", box.out, "--no-progress"], 0)
    assert res.summary["status"] == "ok" and res.summary["rows"] == 11


def test_validate_names_the_user_file(box: Box, base_ssp: Path, capsys: pytest.CaptureFixture):
    target = _ssd_edit('stopTime="1.0"', 'stopTime="abc"')(box, base_ssp)
    check_cli(box, capsys, main, ["validate", target], 2, "bad.ssp", "stopTime")
