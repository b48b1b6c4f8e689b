"""The main job's output as a Rerun user opens it: a recording that the
`rerun` CLI verifies, with the plant's series and the 3-D pose in it, and a
blueprint that opens on the scenario's `[[plots]]` in declared order; read back
with the newest rerun-sdk, it holds the CSV's values."""
import pathlib
import csv as csv_module
import shutil
import subprocess
import tomllib
import uuid

import numpy as np
import pytest
from rerun.chunk import RrdReader

from conftest import ROOT
from conftest import auv_cosim_cli as auv_cosim


def test_stern_step_recording_verifies_and_has_the_plant(tmp_path: pathlib.Path):
    rrd, csv = tmp_path / "out.rrd", tmp_path / "out.csv"
    run = subprocess.run([auv_cosim(), "run", "scenarios/plant_stern_step.toml", "--rrd", str(rrd),
                          "--csv", str(csv)], cwd=ROOT, capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    assert "metrics plant.theta:" in run.stdout + run.stderr
    rerun = shutil.which("rerun")
    assert rerun, "the rerun CLI (pip rerun-sdk) must be on PATH"
    verify = subprocess.run([rerun, "rrd", "verify", str(rrd)], capture_output=True, text=True)
    assert verify.returncode == 0, verify.stderr
    stats = subprocess.run([rerun, "rrd", "stats", str(rrd)], capture_output=True, text=True)
    assert stats.returncode == 0, stats.stderr
    header = csv.read_text().splitlines()[0].split(",")
    assert header[0] == "time" and "plant.z" in header and "plant.delta_s_cmd" in header
    assert len(csv.read_text().splitlines()) == 6002  # header + t0 + 6000 steps


def test_failed_run_names_the_problem(tmp_path: pathlib.Path):
    bad = tmp_path / "bad.toml"
    bad.write_text((ROOT / "scenarios/plant_stern_step.toml").read_text()
                   .replace('set = "plant.delta_s_cmd"', 'set = "plant.delta_q_cmd"')
                   .replace('fmu = "AuvPlant"', f'fmu = "{ROOT / "target/fmu/AuvPlant.fmu"}"'))
    run = subprocess.run([auv_cosim(), "run", str(bad), "--rrd", str(tmp_path / "x.rrd")],
                         cwd=ROOT, capture_output=True, text=True)
    assert run.returncode != 0
    assert "delta_q_cmd" in run.stderr and "bad.toml" in run.stderr, run.stderr


def test_main_job_recording_shows_vehicle_and_reference_model(tmp_path: pathlib.Path):
    """The README's main command: the 100 ft model-following dive."""
    rrd = tmp_path / "dive.rrd"
    run = subprocess.run([auv_cosim(), "run", "scenarios/dive_mfc.toml", "--rrd", str(rrd)],
                         cwd=ROOT, capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    rerun = shutil.which("rerun")
    assert rerun, "the rerun CLI (pip rerun-sdk) must be on PATH"
    assert subprocess.run([rerun, "rrd", "verify", str(rrd)], capture_output=True).returncode == 0
    printed = subprocess.run([rerun, "rrd", "print", str(rrd)], capture_output=True, text=True)
    assert printed.returncode == 0, printed.stderr
    for entity in ["/world/plant", "/world/plant_path", "/world/mfc_model", "/world/mfc_model_path",
                   "/mfc/outputs", "/plant/outputs"]:
        assert entity in printed.stdout, f"{entity} missing from the recording"


def blueprint_of(rrd: pathlib.Path) -> dict:
    """The recording's blueprint store: entity path -> {component: last logged value}."""
    reader = RrdReader(str(rrd))
    stores = reader.blueprints()
    assert len(stores) == 1, f"expected one blueprint in {rrd}, found {stores}"
    entities: dict = {}
    for chunk in reader.stream(store=stores[0]):
        batch = chunk.to_record_batch()
        values = entities.setdefault(str(chunk.entity_path), {})
        for name in batch.schema.names:
            if ":" in name:
                rows = [r for r in batch.column(name).to_pylist() if r is not None]
                if rows:
                    values[name.split(":", 1)[1]] = rows[-1]
    return entities


def opened_views(bp: dict) -> list[tuple[str, dict]]:
    """The views of the layout the recording opens on, in container order (depth first)."""
    root = uuid.UUID(bytes=bytes(bp["/viewport"]["root_container"][0]))

    def walk(path: str):
        node = bp["/" + path]
        if path.startswith("view/"):
            yield path, node
        else:
            for child in node["contents"]:
                yield from walk(child)

    return list(walk(f"container/{root}"))


def legend_names(declared: dict, columns: list[str]) -> dict[str, str]:
    """Legend name -> column: a series' label in a plot, else its column name."""
    names = {c: c for c in columns}
    for plot in declared.get("plots", []):
        for series, label in zip(plot["series"], plot.get("labels", plot["series"])):
            names[series] = label
    return {label: column for column, label in names.items()}


def scalar_entities(rrd: pathlib.Path) -> dict[str, dict]:
    """Every entity with `Scalars` rows of the run's values: {"names": [...], "times": ns,
    "values": (rows, series)}. The run's own step times under `/stats` (wall clock, no column
    of the CSV) are left out: harness/tests/it/cli.rs checks them."""
    reader = RrdReader(str(rrd))
    found: dict[str, dict] = {}
    for chunk in reader.stream(store=reader.recordings()[0]):
        if str(chunk.entity_path).startswith("/stats/"):
            continue
        batch = chunk.to_record_batch()
        entity = found.setdefault(str(chunk.entity_path), {"times": [], "values": []})
        if "SeriesLines:names" in batch.schema.names:
            entity["names"] = batch.column("SeriesLines:names").to_pylist()[-1]
        if "Scalars:scalars" in batch.schema.names:
            entity["times"].append(batch.column("sim_time").cast("int64").to_numpy())
            entity["values"].extend(batch.column("Scalars:scalars").to_pylist())
    return {e: {"names": v["names"], "times": np.concatenate(v["times"]),
                "values": np.array(v["values"], dtype=float)}
            for e, v in found.items() if v["times"]}


def read_csv(path: pathlib.Path) -> tuple[list[str], np.ndarray]:
    with path.open(newline="") as f:
        rows = list(csv_module.reader(f))
    return rows[0], np.array(rows[1:], dtype=float)


SCENARIOS = sorted(p.name for p in (ROOT / "scenarios").glob("*.toml"))


@pytest.mark.parametrize("scenario", SCENARIOS)
def test_recording_opens_on_the_declared_plots_in_order(scenario: str, tmp_path: pathlib.Path):
    declared = tomllib.loads((ROOT / "scenarios" / scenario).read_text())
    plots = declared.get("plots", [])
    assert plots, f"{scenario} declares no [[plots]]"
    rrd, csv = tmp_path / "run.rrd", tmp_path / "run.csv"
    run = subprocess.run([auv_cosim(), "run", f"scenarios/{scenario}", "--rrd", str(rrd),
                          "--csv", str(csv), "--stop", "3"], cwd=ROOT, capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    bp = blueprint_of(rrd)
    views = opened_views(bp)
    vehicle = any(i.get("fmu") == "AuvPlant" for i in declared["instances"].values())
    if vehicle:
        path, view = views.pop(0)
        assert view["class_identifier"] == ["3D"] and view["space_origin"] == ["/world"]
        eye = bp[f"/{path}/EyeControls3D"]
        assert eye["tracking_entity"] == ["/world/plant/hull"], eye
    # Each [[manoeuvre]] table adds one view of its own figures (a turning circle's track map,
    # a zigzag's time series), showing /manoeuvre entities only; the rest are the plots.
    def drawn_from_manoeuvre(path, view):
        origin = view.get("space_origin", [""])[0]
        queries = bp.get(f"/{path}/ViewContents", {}).get("query", [])
        return origin.startswith("/manoeuvre") or bool(queries) and all(
            "/manoeuvre" in q for q in queries)
    manoeuvre_views = [pv for pv in views if drawn_from_manoeuvre(*pv)]
    assert len(manoeuvre_views) == len(declared.get("manoeuvre", [])), manoeuvre_views
    views = [pv for pv in views if not drawn_from_manoeuvre(*pv)]
    assert [v["class_identifier"] for _, v in views] == [["TimeSeries"]] * len(plots)
    header, _ = read_csv(csv)
    columns = header[1:]
    column_of = legend_names(declared, columns)
    entities = scalar_entities(rrd)
    for (path, view), plot in zip(views, plots):
        name = view["display_name"][0]
        assert name == plot["title"] or name.startswith(plot["title"] + " ["), (name, plot)
        if "unit" in plot:
            assert name == f"{plot['title']} [{plot['unit']}]"
        # The view shows whole entities, holding exactly the plot's series.
        queries = bp[f"/{path}/ViewContents"]["query"]
        assert all(q.startswith("+ /plots/") for q in queries), queries
        shown = [column_of[n] for q in queries for n in entities[q[2:]]["names"]]
        assert sorted(shown) == sorted(plot["series"]), (name, queries, shown)
        lo, hi = bp[f"/{path}/ScalarAxis"]["range"][0]
        assert lo < hi, (name, lo, hi)
    # Every recorded channel and probe stays in the recording (reachable in the streams tree):
    # a plot's series under /plots, every other one under its instance (or /probes).
    recorded = [column_of[n] for e in entities.values() for n in e["names"]]
    in_plots = sum(len(p["series"]) for p in plots)
    plotted = {s for p in plots for s in p["series"]}
    assert sorted(set(recorded)) == sorted(columns)
    assert len(recorded) == len(columns) + in_plots - len(plotted), recorded


@pytest.mark.parametrize("scenario", ["dive_mfc", "dive_pid"])
def test_recording_holds_the_values_of_the_csv(scenario: str, tmp_path: pathlib.Path):
    """Read back with the newest rerun-sdk, every series of the .rrd equals its CSV column bit
    for bit, at every base step (an instance with decimation k at its communication points),
    and the vehicle's pose is the plant's x y z."""
    rrd, csv = tmp_path / "run.rrd", tmp_path / "run.csv"
    run = subprocess.run([auv_cosim(), "run", f"scenarios/{scenario}.toml", "--rrd", str(rrd),
                          "--csv", str(csv)], cwd=ROOT, capture_output=True, text=True)
    assert run.returncode == 0, run.stderr
    declared = tomllib.loads((ROOT / "scenarios" / f"{scenario}.toml").read_text())
    header, table = read_csv(csv)
    column_of = legend_names(declared, header[1:])
    times = np.round(table[:, 0] * 1e9).astype(np.int64)
    last = len(times) - 1
    checked = set()
    for entity, e in scalar_entities(rrd).items():
        instances = {column_of[n].split(".")[0] for n in e["names"] if "." in column_of[n]}
        k = max((declared["instances"][i].get("decimation", 1) for i in instances), default=1)
        rows = [n for n in range(len(times)) if n % k == 0 or n == last]
        assert np.array_equal(e["times"], times[rows]), entity
        for j, name in enumerate(e["names"]):
            column = header.index(column_of[name])
            want, got = table[rows, column], e["values"][:, j]
            assert np.array_equal(got, want, equal_nan=True), (entity, name, np.flatnonzero(got != want)[:5])
            checked.add(column_of[name])
    assert checked == set(header[1:])
    pose = scalar_poses(rrd, "/world/plant")
    xyz = table[:, [header.index(f"plant.{v}") for v in "xyz"]].astype(np.float32)
    assert np.array_equal(pose, xyz)


def scalar_poses(rrd: pathlib.Path, entity: str) -> np.ndarray:
    """The translations logged at `entity`, one row per pose."""
    reader = RrdReader(str(rrd))
    rows = []
    for chunk in reader.stream(store=reader.recordings()[0]):
        batch = chunk.to_record_batch()
        if str(chunk.entity_path) == entity and "Transform3D:translation" in batch.schema.names:
            rows.extend(r[0] for r in batch.column("Transform3D:translation").to_pylist())
    return np.array(rows, dtype=np.float32)
