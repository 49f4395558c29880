"""The result of ``Model.sweep``: the JSON report of ``aeropoly sweep
--format json`` (``SweepReport``), turned into one column per quantity."""

from __future__ import annotations

from typing import Any, Dict, List, Mapping


class Sweep(dict):
    """Columns of a sweep, one list per column (``dict``): the parameter's
    values, ``divergence``, ``real_roots`` and ``classes`` (a list per value),
    ``complex_pairs``, ``reversal_NAME`` per output, and ``path`` (``"fast"``:
    an f64 candidate that was clear-cut; ``"exact"``: certified). ``report``
    is the sweep's JSON report as a dict (``exact_points``, ``elapsed_ms``, …)."""

    report: Dict[str, Any]

    def dataframe(self) -> Any:
        """The columns as a ``pandas.DataFrame`` (needs pandas)."""
        import pandas  # noqa: PLC0415 - optional dependency

        return pandas.DataFrame(dict(self))


def sweep_from_report(report: Mapping[str, Any]) -> Sweep:
    """The columns of a sweep report, in the order of ``aeropoly sweep``'s CSV."""
    points: List[Mapping[str, Any]] = report["points"]
    columns: Dict[str, List[Any]] = {
        report["parameter"]: [p["value"] for p in points],
        "divergence": [p["divergence"] for p in points],
        "real_roots": [[r["value"] for r in p["roots"]] for p in points],
        "classes": [[r["class"] for r in p["roots"]] for p in points],
        "complex_pairs": [p["complex_pairs"] for p in points],
    }
    for name in points[0]["reversal"] if points else []:
        columns[f"reversal_{name}"] = [p["reversal"][name] for p in points]
    columns["path"] = [p["path"] for p in points]
    sweep = Sweep(columns)
    sweep.report = dict(report)
    return sweep
