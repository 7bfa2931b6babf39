"""The notebook examples/notebooks/chapter.ipynb is committed without outputs (ctest
python_notebook executes it top to bottom with jupyter-nbconvert)."""
import json

from conftest import ROOT

NOTEBOOK = ROOT / "examples" / "notebooks" / "chapter.ipynb"


def test_the_notebook_is_committed_with_its_outputs_cleared():
    nb = json.loads(NOTEBOOK.read_text())
    code = [c for c in nb["cells"] if c["cell_type"] == "code"]
    assert len(code) >= 8
    for c in code:
        assert c["outputs"] == [] and c["execution_count"] is None, "".join(c["source"])[:60]


def test_the_notebook_covers_the_chapter_s_key_results():
    text = NOTEBOOK.read_text()
    for needle in ("design_utkin", "eta_crit", "Figure 28", "Table 14", "smc.ensemble", "10000", "ECDF"):
        assert needle in text, needle
