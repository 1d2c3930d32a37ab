"""Every shipped case (cases/*/case.toml) loads and passes its checks, and every shipped
study (cases/studies/*/study.toml or study.csv) expands, each run's case loaded."""
import pytest

from conftest import ROOT
from scour import case as case_mod
from scour.study import spec

CASES = sorted((ROOT / "cases").glob("*/case.toml"))
STUDIES = sorted(p for name in ("study.toml", "study.csv")
                 for p in (ROOT / "cases" / "studies").glob(f"*/{name}"))


def _id(path):
    return str(path.relative_to(ROOT / "cases"))


def test_the_lists_are_not_empty():
    # a moved cases/ folder would otherwise leave the test below with nothing to check
    assert len(CASES) >= 10 and len(STUDIES) >= 2, (CASES, STUDIES)


@pytest.mark.parametrize("path", CASES + STUDIES, ids=_id)
def test_shipped_case_or_study_is_valid(path):
    if path.name == "case.toml":
        c = case_mod.load(path)         # scour.case.load runs the checks (CaseError if not)
        assert isinstance(c, case_mod.Case) and c.name == path.parent.name
    else:
        st = spec.load_study(path)      # expands the study and loads every run's case
        assert 1 <= len(st.runs) <= st.max_runs, path
        assert all(isinstance(r.case, case_mod.Case) for r in st.runs)
