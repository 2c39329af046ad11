"""scripts/bases-table's own rules: the three-way verdict from ggk compare's paired rows, and the
merge of a user's extra-*.csv rows into a task's table."""
import importlib.machinery
import importlib.util
import json

import pytest


@pytest.fixture
def table(source):
    loader = importlib.machinery.SourceFileLoader("bases_table", str(source / "scripts" / "bases-table"))
    spec = importlib.util.spec_from_loader("bases_table", loader)
    module = importlib.util.module_from_spec(spec)
    loader.exec_module(module)
    return module


def test_a_side_needs_both_tests(table):
    row = {"difference": 0.3, "p_value": 0.001, "signed_rank": {"p_value": 0.002}, "n_a": 30,
           "n_b": 30}
    assert table.verdict(row) == "GGK worse"  # the row is basis - GGK
    assert table.verdict(dict(row, difference=-0.3)) == "GGK better"
    assert table.verdict(dict(row, signed_rank={"p_value": 0.2})) == "not distinguishable"
    assert table.verdict(dict(row, p_value=0.06)) == "not distinguishable"
    constant = {"difference": -1.0, "constant": True, "n_a": 5, "n_b": 5}
    assert table.verdict(constant) == "GGK better"
    assert table.verdict(dict(constant, n_a=1)) == "not distinguishable"


def test_extra_rows_join_the_table_and_ggk_compare_reads_them(table, source, tmp_path):
    import ggk
    from conftest import run_ggk

    config = json.load(open(source / "data" / "experiments" / "bases" / "mountain-car.json"))
    config["domain"] = "mountain-car:" + str(source / "data" / "classic" / "mountain-car-anywhere.json")
    config["methods"] = [{"name": "GGK-S", "basis": "ggk", "sigma": [0.1], "kernels": [10],
                          "ridge": 0.001}]
    config.update(walks=30, trials=3, quick_trials=3, discretize="kmeans:40")
    del config["reference_resolution"]
    path = tmp_path / "c.json"
    path.write_text(json.dumps(config))
    folder = tmp_path / "task"
    ggk.run_experiment(str(path), out=str(folder), quick=True)
    ggk.run_basis(path, "Mine", ggk.FourierBasis(2, [-1.2, -0.07], [0.5, 0.07]), quick=True,
                  out=folder / "extra-Mine.csv")
    merged, rows, extra = table.merged_trials(str(folder))
    assert extra == ["Mine"] and len(rows) == 6
    out = run_ggk("compare", merged, "--a", "Mine@9", "--b", "GGK-S@10", "--metric", "test_score",
                  "--json")
    assert json.loads(out)["rows"][0]["n_a"] == 3
    (folder / "extra-Bad.csv").write_text("trial,method\n0,Bad\n")
    with pytest.raises(SystemExit):
        table.merged_trials(str(folder))
