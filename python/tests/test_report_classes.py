"""The Python result classes mirror the JSON report: for each class in
``aeropoly._report.MIRRORS``, every property of the report objects it mirrors
(``$defs`` of docs/report.schema.json, generated from the Rust report types)
is a field, and every field is such a property or a declared extra. A new
report field, or a renamed one, fails here until the class follows."""

import dataclasses
import json
from pathlib import Path

import pytest

import aeropoly
from aeropoly._report import MIRRORS

ROOT = Path(__file__).resolve().parents[2]
SCHEMA = json.loads((ROOT / "docs" / "report.schema.json").read_text())
DEFS = SCHEMA["$defs"]


def expected_fields(mirror):
    props = set()
    for name in mirror.objects:
        assert name in DEFS, f"{name} is not an object of docs/report.schema.json"
        props |= set(DEFS[name]["properties"])
    return {mirror.renamed.get(p, p) for p in props} | set(mirror.extra)


@pytest.mark.parametrize("cls", list(MIRRORS), ids=lambda c: c.__name__)
def test_fields_match_the_schema(cls):
    mirror = MIRRORS[cls]
    fields = {f.name for f in dataclasses.fields(cls)}
    expected = expected_fields(mirror)
    assert fields - expected == set(), f"{cls.__name__} has fields the report does not"
    assert expected - fields == set(), f"{cls.__name__} lacks fields of {mirror.objects}"
    for old in mirror.renamed:
        assert any(old in DEFS[o]["properties"] for o in mirror.objects), f"{old} is renamed but not in the report"


def test_every_public_result_class_is_mirrored():
    public = {getattr(aeropoly, n) for n in aeropoly.__all__}
    dataclasses_ = {c for c in public if isinstance(c, type) and dataclasses.is_dataclass(c)}
    assert dataclasses_ == set(MIRRORS)


def test_the_mirrored_objects_are_the_report_objects_python_reads():
    # Where the report nests them: a class for each root-like, output-like and
    # critical object of the analysis report.
    report = SCHEMA["properties"]
    assert set(report) >= {"real_roots", "complex_roots", "outputs", "crossovers", "stability", "critical"}
    mirrored = {o for m in MIRRORS.values() for o in m.objects}
    for name in ["CharacteristicRootReport", "ComplexRootReport", "OutputReport", "CrossoverReport",
                 "IntervalReport", "CriticalReport", "CriticalRootReport", "MergedRootReport", "RootReport"]:
        assert name in mirrored
