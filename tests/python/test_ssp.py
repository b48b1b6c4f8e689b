"""SSP and OSP-IS interop: our exports validate against the SSP 1.0 schemas and run in libcosim
(libcosimpy), in Ecos (ecospy, FMI 2.0 and 3.0 builds, one named parameter set) and in fmpy's
SSP master, ending where our own master ends; a loop of two feed-through fixtures runs in
libcosim as in our Jacobi algorithm, from an SSP and from an OSP-IS folder that couples them
through a variable group.

libcosim: dive_pid (plant + PidAutopilot at decimation 5, two events) exported both ways; the
events come from the exported libcosim scenario file (scenario manager). fmpy: its SSP master
steps every component with one fixed step and has no events, so it runs the open-loop plant
scenarios only; their event becomes a system input connector, the one time-varying input
`simulate_ssp` takes (the test adds it to a copy of the exported SSD).
"""
import csv
import os
import pathlib
import shutil
import zipfile

import numpy as np
import pytest

from conftest import ROOT, cargo_run, fmu

import fmpy.ssp.ssd as fmpy_ssd


def libcosim():
    """libcosimpy's execution module; missing is a failure (requirements.txt has it)."""
    try:
        import libcosimpy.CosimExecution as cosim
    except ImportError as e:
        pytest.fail(f"libcosimpy is not installed (pip install -r tests/python/requirements.txt): {e}")
    return cosim


def ecos():
    """ecospy's simulation class; missing is a failure in CI (requirements.txt has it)."""
    try:
        from ecospy import EcosSimulation
    except ImportError as e:
        if os.environ.get("CI"):
            pytest.fail(f"ecospy is not installed: {e}")
        pytest.skip(f"ecospy is not installed: {e}")
    return EcosSimulation


def export(tmp: pathlib.Path, name: str) -> tuple[pathlib.Path, pathlib.Path]:
    ssp = tmp / f"{name}.ssp"
    osp = tmp / f"{name}_osp"
    cargo_run("run", "-q", "-p", "auv-harness", "--", "export",
              str(ROOT / "scenarios" / f"{name}.toml"), "--ssp", str(ssp), "--osp", str(osp))
    return ssp, osp


def our_run(tmp: pathlib.Path, scenario: pathlib.Path) -> dict[str, np.ndarray]:
    out = tmp / (scenario.stem + ".ours.csv")
    cargo_run("run", "-q", "-p", "auv-harness", "--", "run", str(scenario), "--no-rrd",
              "--csv", str(out))
    with open(out) as f:
        rows = list(csv.reader(f))
    return {h: np.array([float(r[i]) for r in rows[1:]]) for i, h in enumerate(rows[0])}


@pytest.fixture(scope="module")
def dive_pid(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("ssp")
    ssp, osp = export(tmp, "dive_pid")
    return ssp, osp, our_run(tmp, ROOT / "scenarios" / "dive_pid.toml")


@pytest.mark.parametrize("name", ["dive_pid", "plant_stern_step", "depth_lqg_disturbance",
                                  "dive_mfc", "seed002_pitch_step"])
def test_exported_ssd_validates_against_the_ssp_schemas(tmp_path, name):
    ssp, _ = export(tmp_path, name)
    ssd = fmpy_ssd.read_ssd(str(ssp), validate=True)
    assert [c.name for c in ssd.system.elements] == sorted(c.name for c in ssd.system.elements)


def hand_written_ssp(tmp_path: pathlib.Path, with_fmus: bool) -> pathlib.Path:
    src = ROOT / "tests" / "fixtures" / "ssp" / "depth_hold"
    ssp = tmp_path / "depth_hold.ssp"
    with zipfile.ZipFile(ssp, "w") as z:
        for f in ["SystemStructure.ssd", "resources/plant.ssv"]:
            z.write(src / f, f)
        if with_fmus:
            for ident in ["AuvPlant", "PidAutopilot"]:
                z.write(fmu(ident), f"resources/{ident}.fmu")
    return ssp


def test_the_hand_written_ssp_validates(tmp_path):
    ssd = fmpy_ssd.read_ssd(str(hand_written_ssp(tmp_path, False)), validate=True)
    assert len(ssd.system.connections) == 7


def test_the_hand_written_ssp_runs_in_libcosim(tmp_path):
    cosim = libcosim()
    from libcosimpy.CosimObserver import CosimObserver

    ex = cosim.CosimExecution.from_ssp_file(str(hand_written_ssp(tmp_path, True)))
    observer = CosimObserver.create_last_value()
    assert ex.add_observer(observer)
    plant = ex.slave_index_from_instance_name("plant")
    refs = {v.name.decode(): v.reference for v in ex.slave_variables(plant)}
    assert ex.simulate_until(int(30e9))
    z, u = observer.last_real_values(plant, [refs["z"], refs["u"]])
    assert abs(z - 10.0) < 0.5 and abs(u - 1.885) < 0.05, (z, u)


@pytest.mark.parametrize("form", ["ssp", "osp"])
def test_libcosim_runs_the_export_to_our_end_state(dive_pid, form, capfd):
    cosim = libcosim()
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimManipulator import CosimManipulator
    from libcosimpy.CosimObserver import CosimObserver

    ssp, osp, ours = dive_pid
    log_output_level(CosimLogLevel.INFO)
    if form == "ssp":
        ex = cosim.CosimExecution.from_ssp_file(str(ssp))
    else:
        ex = cosim.CosimExecution.from_osp_config_file(str(osp))
    manager = CosimManipulator.create_scenario_manager()
    assert ex.add_manipulator(manager)
    observer = CosimObserver.create_last_value()
    assert ex.add_observer(observer)
    assert ex.load_scenario(manager, str(osp / "dive_pid.scenario.json"))
    plant = ex.slave_index_from_instance_name("plant")
    refs = {v.name.decode(): v.reference for v in ex.slave_variables(plant)}
    traj = []
    for _ in range(20000):  # 200 s in base steps, each compared with our row at that time
        assert ex.step(1)
        traj.append(observer.last_real_values(plant, [refs["z"], refs["psi"]]))
    assert ex.status().current_time == int(200e9)
    del ex
    log = capfd.readouterr()
    # libcosim logs FMI Library's messages to standard output; INFO proves the capture works.
    assert "Loading scenario" in log.out + log.err
    assert "[error]" not in log.out + log.err, (log.out + log.err)[-3000:]
    traj = np.array(traj)
    dz = traj[:, 0] - ours["plant.z"][1:]
    dpsi = traj[:, 1] - ours["plant.psi"][1:]
    z, psi = traj[-1]
    print(f"libcosim {form} - ours: max |dz| {np.max(np.abs(dz)):.3e} m at "
          f"t = {(np.argmax(np.abs(dz)) + 1) * 0.01:.2f} s, max |dpsi| {np.max(np.abs(dpsi)):.3e} "
          f"rad at t = {(np.argmax(np.abs(dpsi)) + 1) * 0.01:.2f} s; at 200 s z {dz[-1] / z:.2e}, "
          f"psi {dpsi[-1] / psi:.2e} relative")
    # The depth and heading steps happened (the events reached the autopilot) ...
    assert abs(z - 20.0) < 0.05 and abs(psi - 0.5235987755982988) < 0.01, (z, psi)
    # ... and the run is ours to rounding: both masters exchange connected values in
    # Initialization Mode, so the PID starts from the measured 10 m in both. Measured:
    # 4.6e-14 m in depth, 1.2e-15 rad in heading on the way, 7.1e-16 and 8.5e-16 relative at
    # 200 s; the bounds are those with a margin of 10.
    assert z == pytest.approx(ours["plant.z"][-1], rel=1e-14, abs=0)
    assert psi == pytest.approx(ours["plant.psi"][-1], rel=1e-14, abs=0)
    assert np.max(np.abs(dz)) < 5e-13 and np.max(np.abs(dpsi)) < 1.3e-14


def fmi3_variant(tmp: pathlib.Path, name: str) -> pathlib.Path:
    """A copy of scenario `name` with every instance on its FMI 3.0 build (`fmi = 3`)."""
    lines = []
    for line in (ROOT / "scenarios" / f"{name}.toml").read_text().splitlines():
        lines.append(line)
        if line.strip().startswith("fmu = "):
            lines.append("fmi = 3")
    out = tmp / f"{name}_fmi3.toml"
    out.write_text("\n".join(lines) + "\n")
    return out


SSD = "{http://ssp-standard.org/SSP1/SystemStructureDescription}"
SSV = "{http://ssp-standard.org/SSP1/SystemStructureParameterValues}"


@pytest.mark.parametrize("fmi", [2, 3])
def test_ecos_runs_the_export_to_our_end_state(dive_pid, tmp_path, fmi):
    """Ecos applies one named parameter set per run: the export names every component's set
    after the scenario, so `init(parameter_set="dive_pid")` configures the whole system."""
    import tomllib
    import xml.etree.ElementTree as ET

    EcosSimulation = ecos()
    _, _, ours = dive_pid
    scenario = ROOT / "scenarios" / "dive_pid.toml" if fmi == 2 else fmi3_variant(tmp_path, "dive_pid")
    ssp = tmp_path / f"dive_pid_fmi{fmi}.ssp"
    cargo_run("run", "-q", "-p", "auv-harness", "--", "export", str(scenario), "--ssp", str(ssp))
    with zipfile.ZipFile(ssp) as z:
        ssd = ET.fromstring(z.read("SystemStructure.ssd"))
        for c in ssd.iter(f"{SSD}Component"):
            with z.open(c.get("source")) as fmu, zipfile.ZipFile(fmu) as f:
                assert f'fmiVersion="{fmi}.0"'.encode() in f.read("modelDescription.xml"), c.get("name")
    sets = {s.get("name") for s in ssd.iter(f"{SSV}ParameterSet")}
    assert sets == {"dive_pid"}, sets
    sim = EcosSimulation(step_size=0.01, ssp_path=str(ssp))
    sim.init(0.0, parameter_set="dive_pid")
    # Our events are not SSP: at each event time the test sets what the scenario sets.
    scenario = tomllib.loads((ROOT / "scenarios" / "dive_pid.toml").read_text())
    for e in sorted(scenario["events"], key=lambda e: e["time"]):
        sim.step_until(e["time"])
        instance, variable = e["set"].split(".")
        sim.set_real(f"{instance}::{variable}", float(e["value"]))
    sim.step_until(200.0)
    z, psi = sim.get_real("plant::z"), sim.get_real("plant::psi")
    sim.terminate()
    print(f"Ecos (FMI {fmi}.0) - ours at 200 s: z {z / ours['plant.z'][-1] - 1:.2e}, "
          f"psi {psi / ours['plant.psi'][-1] - 1:.2e} relative")
    assert z == pytest.approx(ours["plant.z"][-1], rel=1e-6, abs=0)
    assert psi == pytest.approx(ours["plant.psi"][-1], rel=1e-6, abs=0)


EVENT_INPUT = """<ssd:Connectors><ssd:Connector name="{var}" kind="input"><ssc:Real/></ssd:Connector></ssd:Connectors>
    <ssd:Elements>"""


def with_event_input(ssp: pathlib.Path, out: pathlib.Path, var: str) -> None:
    """Copy `ssp` with a system input connector `var` wired to plant.`var` (for fmpy only)."""
    with zipfile.ZipFile(ssp) as src, zipfile.ZipFile(out, "w") as dst:
        for item in src.infolist():
            data = src.read(item.filename)
            if item.filename == "SystemStructure.ssd":
                text = data.decode()
                text = text.replace("<ssd:Elements>", EVENT_INPUT.format(var=var), 1)
                text = text.replace(
                    "<ssd:Connectors>\n          <ssd:Connector name=\"u\"",
                    f"<ssd:Connectors>\n          <ssd:Connector name=\"{var}\" kind=\"input\"><ssc:Real/></ssd:Connector>\n          <ssd:Connector name=\"u\"", 1)
                text = text.replace(
                    "    </ssd:Elements>",
                    f"    </ssd:Elements>\n    <ssd:Connections><ssd:Connection startConnector=\"{var}\" endElement=\"plant\" endConnector=\"{var}\"/></ssd:Connections>", 1)
                data = text.encode()
            dst.writestr(item, data)


@pytest.mark.parametrize("name,var,value", [("plant_stern_step", "delta_s_cmd", 0.0872665),
                                            ("plant_turn", "delta_r_cmd", 0.349066)])
def test_fmpy_runs_the_open_loop_plant_scenarios(tmp_path, name, var, value):
    from fmpy.ssp.simulation import simulate_ssp

    ssp, _ = export(tmp_path, name)
    ours = our_run(tmp_path, ROOT / "scenarios" / f"{name}.toml")
    patched = tmp_path / f"{name}_fmpy.ssp"
    with_event_input(ssp, patched, var)
    # fmpy reads parameter bindings but applies only the parameter_set it is given.
    ssd = fmpy_ssd.read_ssd(str(patched), validate=True)
    params = fmpy_ssd.ParameterSet(name="bindings")
    for c in ssd.system.elements:
        for b in c.parameterBindings:
            for s in b.parameterValues:
                for p in s.parameters:
                    params.parameters.append(fmpy_ssd.Parameter(
                        name=f"{c.name}.{p.name}", type=p.type, value=float(p.value)))
    h = 0.01
    # fmpy moves a connection's value after the step, so the plant sees input(t - h) in the
    # step from t: switch one step early to land the event at t = 5 s as our master does.
    res = simulate_ssp(str(patched), start_time=0.0, stop_time=60.0, step_size=h,
                       parameter_set=params,
                       input={var: lambda t: value if t >= 5.0 - h - 1e-9 else 0.0})
    # fmpy's row k holds the outputs after the step from t_k, i.e. our row k + 1; its time is a
    # running sum, which takes one step more to pass 60 s: compare the first 6000 steps.
    n = 6000
    assert len(res) >= n and abs(res["time"][n - 1] - 59.99) < 1e-9, res["time"][-3:]
    # Same FMU, same steps, same inputs: the states agree bit for bit (measured).
    for col in ["z", "theta", "psi", "u", "r", "delta_s", "delta_r"]:
        np.testing.assert_array_equal(res[f"plant.{col}"][:n], ours[f"plant.{col}"][1:n + 1],
                                      err_msg=col)
    assert abs(ours["plant.z"][-1] - ours["plant.z"][0]) > 0.1 or abs(ours["plant.psi"][-1]) > 0.1


RING = """stop_time = 2.0
step = 0.1
algorithm = "jacobi"
connections = ["plant.y -> ctrl.u", "ctrl.y -> plant.u"]
[instances.ctrl]
fmu = "{gain}"
[instances.ctrl.parameters]
k = 0.5
[instances.plant]
fmu = "{feedlag}"
record = ["@outputs", "x"]
[instances.plant.parameters]
d = 0.4
b = 1.0
tau = 0.3
"""


def ring_in_libcosim(ex, columns) -> np.ndarray:
    """The 20 steps of the ring in libcosim execution `ex`: per step, the real values of
    `columns` ((instance, variable) pairs)."""
    from libcosimpy.CosimObserver import CosimObserver

    observer = CosimObserver.create_last_value()
    assert ex.add_observer(observer)
    index = {name: ex.slave_index_from_instance_name(name) for name in ["ctrl", "plant"]}
    refs = {name: {v.name.decode(): v.reference for v in ex.slave_variables(i)}
            for name, i in index.items()}
    traj = []
    for _ in range(20):
        assert ex.step(1)
        traj.append([observer.last_real_values(index[i], [refs[i][v]])[0] for i, v in columns])
    return np.array(traj)


def test_libcosim_runs_a_loop_of_two_feedthrough_fixtures_as_our_jacobi_does(tmp_path, fixture_fmu):
    """The gain and feedlag fixtures coupled both ways, each output depending directly on the
    input the other drives: a real algebraic loop, which both masters step by Jacobi."""
    cosim = libcosim()
    scenario = tmp_path / "ring.toml"
    scenario.write_text(RING.format(gain=fixture_fmu("gain"), feedlag=fixture_fmu("feedlag")))
    ours = our_run(tmp_path, scenario)
    ssp = tmp_path / "ring.ssp"
    cargo_run("run", "-q", "-p", "auv-harness", "--", "export", str(scenario), "--ssp", str(ssp))
    columns = [("ctrl", "y"), ("plant", "y"), ("plant", "x")]
    traj = ring_in_libcosim(cosim.CosimExecution.from_ssp_file(str(ssp)), columns)
    want = np.array([ours[f"{i}.{v}"][1:] for i, v in columns]).T
    print(f"libcosim - ours on the loop: max |d| {np.max(np.abs(traj - want)):.3e}")
    assert abs(want[-1, 1]) > 0.5, "the bias drives the loop away from zero"
    np.testing.assert_allclose(traj, want, rtol=0, atol=1e-12)


def test_libcosim_runs_the_osp_ring_folder_through_its_variable_group_as_we_do(tmp_path, fixture_fmu):
    """tests/fixtures/osp/ring: the same loop as one VariableGroupConnection of two nested
    Force/LinearVelocity groups (from each fixture's OspModelDescription.xml), read from the
    same folder by libcosim and by our OSP-IS import (which runs fixedStep as Jacobi)."""
    cosim = libcosim()
    folder = tmp_path / "ring_osp"
    shutil.copytree(ROOT / "tests" / "fixtures" / "osp" / "ring", folder)
    for name in ["gain", "feedlag"]:
        shutil.copy(fixture_fmu(name), folder / f"{name}.fmu")
    ours = our_run(tmp_path, folder)
    columns = [("ctrl", "y"), ("plant", "y")]
    traj = ring_in_libcosim(cosim.CosimExecution.from_osp_config_file(str(folder)), columns)
    want = np.array([ours[f"{i}.{v}"][1:] for i, v in columns]).T
    print(f"libcosim - ours on the OSP-IS loop: max |d| {np.max(np.abs(traj - want)):.3e}")
    # Both ends connected: the bias drives the loop, and the gain passes it on.
    assert abs(want[-1, 1]) > 0.5 and abs(want[-1, 0]) > 0.25, want[-1]
    np.testing.assert_allclose(traj, want, rtol=0, atol=1e-12)
