"""The example notebook, executed headless (nbclient), with its outputs checked."""

from pathlib import Path

from _require import need

nbclient = need("nbclient")
nbformat = need("nbformat")

NOTEBOOK = Path(__file__).resolve().parents[2] / "examples" / "notebooks" / "two_segment_divergence.ipynb"


def outputs(cell, kind):
    out = []
    for o in cell.get("outputs", []):
        if o["output_type"] == "stream" and kind == "text/plain":
            out.append(o["text"])
        elif o["output_type"] in ("execute_result", "display_data") and kind in o["data"]:
            out.append(o["data"][kind])
    return "".join(out)


def test_the_notebook_runs_and_shows_the_textbook_values():
    nb = nbformat.read(NOTEBOOK, as_version=4)
    nbclient.NotebookClient(nb, timeout=120, kernel_name="python3").execute()
    code = [c for c in nb.cells if c.cell_type == "code"]
    assert not [o for c in code for o in c.get("outputs", []) if o["output_type"] == "error"]
    text = [outputs(c, "text/plain") for c in code]
    assert "[Fraction(6, 1), Fraction(-7, 1), Fraction(1, 1)]" in text[1]
    assert "1.0 entry [Fraction(1, 2), Fraction(1, 1)]" in text[1]
    assert "q̄ = 6.0: transition, index 1 → 2" in text[2]
    assert "Characteristic polynomial" in outputs(code[3], "text/markdown")
    assert "[1, 6]" in text[4]
    assert outputs(code[5], "image/svg+xml").startswith("<svg")
    assert "[None, 2.0, 1.0]" not in text[6] and "[-1.0, 0.0, 1.0] [2.0, 1.0," in text[6]
    assert "[Fraction(6, 1), Fraction(-6, 1), Fraction(1, 1)]" in text[6]
    assert "same roots" in text[7]
