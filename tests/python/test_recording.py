"""The main job's output as a Rerun user opens it: a recording that the
`rerun` CLI verifies, with the plant's series and the 3-D pose in it, and a
blueprint that opens on the scenario's `[[plots]]` in declared order."""
import pathlib
import csv as csv_module
import shutil
import subprocess
import tomllib
import uuid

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


def series_of(query: str) -> str:
    """`+ /plant/outputs/length_m/z` -> `plant.z`; `+ /probes/depth_error` -> `depth_error`."""
    assert query.startswith("+ /"), query
    parts = query[3:].replace("\\", "").split("/")
    return parts[1] if parts[0] == "probes" else f"{parts[0]}.{parts[-1]}"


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
    assert [v["class_identifier"] for _, v in views] == [["TimeSeries"]] * len(plots)
    for (path, view), plot in zip(views, plots):
        name = view["display_name"][0]
        assert name == plot["title"] or name.startswith(plot["title"] + " ["), (name, plot)
        if "unit" in plot:
            assert name == f"{plot['title']} [{plot['unit']}]"
        queries = bp[f"/{path}/ViewContents"]["query"]
        assert [series_of(q) for q in queries] == plot["series"], (name, queries)
        lo, hi = bp[f"/{path}/ScalarAxis"]["range"][0]
        assert lo < hi, (name, lo, hi)
    # Every recorded channel and probe stays in the recording (reachable in the streams tree).
    with csv.open(newline="") as f:
        columns = next(csv_module.reader(f))[1:]
    reader = RrdReader(str(rrd))
    entities = {str(c.entity_path) for c in reader.stream(store=reader.recordings()[0])}
    scalars = {e for e in entities if not e.startswith("/world") and not e.startswith("/__")}
    assert len(scalars) == len(columns), sorted(scalars)
