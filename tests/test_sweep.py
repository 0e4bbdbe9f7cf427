"""``roadload sweep`` and the study engine: real SUMO (libsumo), real Dask local clusters.

The sweeps run the reduced hilltown configuration (``hilltown_test.sumocfg``, every car
the ``ev_car`` EV) for a few tens of simulated seconds. One local cluster of 2 worker
processes (:data:`engine`) serves the module; the 1-worker comparison and the command
line start their own.
"""

from __future__ import annotations

import glob
import json
import os
import signal
import subprocess
import sys
import time
import xml.etree.ElementTree as ET
from pathlib import Path

import pandas as pd
import pytest
from numpy.testing import assert_allclose

from roadload.cli import main as cli
from roadload.errors import UserError
from roadload.study import spec as spec_mod
from roadload.study.engine import Engine
from roadload.study.sweep import run_sweep, write_run_config
from roadload.sim.runner import VTypeCatalog, read_sumocfg

HILLTOWN = Path(__file__).resolve().parents[1] / "sumo_scenarios" / "hilltown"
TEST_CFG = HILLTOWN / "hilltown_test.sumocfg"


@pytest.fixture(scope="module")
def engine():
    with Engine(jobs=2, progress=False) as e:
        yield e


def write_spec(directory: Path, body: str, name: str = "sweep.toml") -> Path:
    path = directory / name
    path.write_text(f'scenario = "{TEST_CFG}"\n' + body)
    return path


# ------------------------------------------------------------------ specs, before any run
@pytest.mark.parametrize("body, needle", [
    ("colour = 1\n", "'colour': unknown key"),
    ("[vtype]\nmaas = [1500, 1800]\n", "'vtype.maas': 'maas' is not a SUMO vType attribute"),
    ("[vtype]\nroadload.cgHieght = 0.5\n", "'vtype.roadload.cgHieght': 'roadload.cgHieght' is not a roadload parameter"),
    # issue 27: a misspelt device parameter ran 18 simulations with the default charge
    ("[vtype]\ndevice.battery.chargLevel = [20000, 30000]\n",
     "'vtype.device.battery.chargLevel': 'device.battery.chargLevel' is not a parameter of "
     "SUMO 1.28's devices (did you mean 'device.battery.chargeLevel'?)"),
    ("[vtype]\nhas.batery.device = true\n", "(did you mean 'has.battery.device'?)"),
    ("[vtype]\nairDragCoeficient = 0.3\n", "(did you mean 'airDragCoefficient'?)"),
    ("[vtype]\nmaas = [1500, 1800]\n", "(did you mean 'mass'?)"),
    ("[vtype]\npreset = [\"sumo-default\", \"ebus-13m\"]\n", "'vtype.preset': unknown vehicle preset 'ebus-13m'"),
    ("[vtype]\nmass = []\n", "'vtype.mass': an empty list"),
    ("[vtype]\nmass = [1500, \"heavy\"]\n", "'vtype.mass': mixes numbers, booleans and strings"),
    ("[settings]\nwind_speed_mps = [0, \"gusty\"]\n", "'settings.wind_speed_mps': 'gusty' is not a finite number"),
    ("[settings]\ngrade_source = [\"lanes\", \"dem\"]\n", "'settings.grade_source': 'dem' is not one of lanes, sumo"),
    ("[settings]\nhumidity = 0.5\n", "'settings.humidity': unknown setting"),
    ("[settings]\npressure_pa = 90000\n", "'settings': pressure_pa needs temperature_c"),
    ("[settings]\ntemperature_c = [0, 20]\nair_density_kgpm3 = 1.2\n", "'settings': give one of"),
    ("[demand]\nroutes = [\"background_light.rou.xml\", \"rush.rou.xml\"]\n",
     "'demand.routes': route file not found: rush.rou.xml"),
    ("seeds = [1, 1]\n", "'seeds': a value is listed twice"),
    ("seeds = [1.5]\n", "'seeds': 1.5 is not an integer"),
    ("end = -10\n", "'end': must be one positive number"),
    ("vtypes = [\"bus\"]\n", "'vtypes': no vType 'bus' in the scenario's files (they define: ev_car)"),
    ("seeds = [1, 2]\nzip = [[\"seed\", \"vtype.mass\"]]\n[vtype]\nmass = [1, 2, 3]\n",
     "'zip': the axes of a group need as many values each: seed has 2, vtype.mass has 3"),
    ("seeds = [1, 2]\nzip = [[\"seed\", \"wind_speed_mps\"]]\n", "'zip': 'wind_speed_mps' is not an axis"),
    ("[vtype]\nmass = [1500\n", "not valid TOML"),
])
def test_a_bad_spec_fails_with_one_line_naming_the_key_before_any_run(tmp_path, capsys, body, needle):
    spec = write_spec(tmp_path, body)
    out = tmp_path / "out"
    code = cli.main(["sweep", str(spec), "--out", str(out)])
    err = capsys.readouterr().err
    assert code == 2
    assert needle in err, err
    assert err.startswith(f"roadload: error: {spec}: ")
    assert len(err.strip().splitlines()) == 1 and "Traceback" not in err
    assert not out.exists()


def test_product_zip_and_run_keys(tmp_path):
    spec = write_spec(tmp_path, "seeds = [1, 2]\nzip = [[\"vtype.mass\", \"vtype.device.battery.capacity\"]]\n"
                                "[vtype]\nmass = [1500, 2000, 2500]\ndevice.battery.capacity = [30000, 40000, 50000]\n"
                                "roadload.cgHeight = 0.6\n[settings]\nwind_speed_mps = [0, 5]\n")
    sweep = spec_mod.load(spec)
    # 3 zipped (mass, capacity) x 2 winds x 2 seeds, the first axis slowest
    assert len(sweep.runs) == 12
    assert [r.values["vtype.mass"] for r in sweep.runs[:4]] == [1500] * 4
    assert {(r.values["vtype.mass"], r.values["vtype.device.battery.capacity"]) for r in sweep.runs} \
        == {(1500, 30000), (2000, 40000), (2500, 50000)}
    assert [(r.values["wind_speed_mps"], r.values["seed"]) for r in sweep.runs[:4]] == [(0, 1), (0, 2), (5, 1), (5, 2)]
    assert dict(sweep.runs[0].vtype_changes)["roadload.cgHeight"] == 0.6   # fixed, in every run
    assert "roadload.cgHeight" not in sweep.axes
    assert len({r.key for r in sweep.runs}) == 12
    # the key is the parameters': the same in another file, other for another value
    again = spec_mod.load(write_spec(tmp_path, spec.read_text().split("\n", 1)[1], "copy.toml"))
    assert [r.key for r in again.runs] == [r.key for r in sweep.runs]
    other = spec_mod.load(write_spec(tmp_path, spec.read_text().split("\n", 1)[1].replace("0.6", "0.7"), "o.toml"))
    assert not {r.key for r in other.runs} & {r.key for r in sweep.runs}


def test_changed_vtype_copies_drop_the_old_sumo_names_and_keep_id_and_vclass(tmp_path):
    from roadload.io import vtypes as vt

    src = tmp_path / "types.add.xml"
    src.write_text("""<additional>
    <vType id="ev" vClass="taxi" emissionClass="Energy/unknown" accel="2.6">
        <param key="vehicleMass" value="1700"/>
        <param key="maximumBatteryCapacity" value="20000"/>
        <param key="roadload.cgHeight" value="0.4"/>
    </vType>
    <vType id="other" mass="900"/>
</additional>
""")
    dst = tmp_path / "copy.xml"
    # SUMO reads the old maximumBatteryCapacity before device.battery.capacity: it must go
    assert vt.write_changed_vtypes(src, dst, ["ev"], changes={"mass": 2100,
                                   "device.battery.capacity": 64000.0, "accel": 1.5}) == 1
    got = vt.read_vtypes(dst)
    assert got["ev"].attrs["mass"] == "2100" and got["ev"].attrs["accel"] == "1.5"
    assert got["ev"].params == {"roadload.cgHeight": "0.4", "device.battery.capacity": "64000.0"}
    assert got["other"].attrs == {"id": "other", "mass": "900"}
    p = got["ev"].to_params()
    assert (p.mass_kg, p.battery_capacity_wh, p.cg_height_m) == (2100.0, 64000.0, 0.4)
    # a preset replaces the vehicle, the id and vClass stay, the [vtype] keys come after it
    vt.write_changed_vtypes(src, dst, ["ev"], base=vt.vtype_def("ebus-12m"), changes={"loading": 500})
    bus = vt.read_vtypes(dst)["ev"]
    assert bus.attrs["vClass"] == "taxi" and bus.attrs["length"] == "12.0"
    assert bus.params["roadload.cgHeight"] == "1.1"   # the preset's, not the 0.4 it had
    assert "maximumBatteryCapacity" not in bus.params and "vehicleMass" not in bus.params
    assert bus.to_params().mass_kg == 13000 + 500
    assert bus.to_params().battery_capacity_wh == 300000


@pytest.mark.sumo
def test_vtype_values_reach_sumo_and_the_model_alike(tmp_path):
    """The run's changed vType file is what SUMO loads and what the model reads."""
    from roadload.sim.runner import RunOptions, run

    spec = write_spec(tmp_path, "end = 5\n[vtype]\nmass = 2345\ndevice.battery.capacity = 51000\n"
                                "roadload.cgHeight = 0.7\n")
    sweep = spec_mod.load(spec)
    seen = {}

    def probe(listener, time_s):
        vt = listener.conn.api.vehicletype
        seen["sumo_mass"] = vt.getMass("ev_car")
        seen["sumo_capacity"] = float(vt.getParameter("ev_car", "device.battery.capacity"))

    tmp = tmp_path / "run"
    tmp.mkdir()
    config, changed = write_run_config(sweep.runs[0], tmp)
    assert list(changed) == [HILLTOWN / "vtypes.add.xml"]
    result = run(RunOptions(config=config, end_s=5, progress=False, hooks=(probe,)))
    files = read_sumocfg(config)
    model = VTypeCatalog(files.route_files + files.additional_files)("ev_car")[0]
    assert seen["sumo_mass"] == 2345.0 and model.mass_kg == 2345.0
    assert seen["sumo_capacity"] == 51000.0 and model.battery_capacity_wh == 51000.0
    assert model.cg_height_m == 0.7
    assert result.status == "complete"


# ------------------------------------------------------------------ real sweeps
@pytest.mark.sumo
def test_a_2x2_sweep(tmp_path, engine):
    spec = write_spec(tmp_path, "end = 40\nseeds = 3\n[vtype]\nmass = [1500, 2200]\n"
                                "[settings]\nwind_speed_mps = [0, 10]\n")
    out = tmp_path / "out"
    result = run_sweep(spec_mod.load(spec), out, engine=engine)
    assert set(result.status.values()) == {"ok"}
    runs = pd.read_csv(out / "runs.csv")
    vehicles = pd.read_parquet(out / "vehicles.parquet")
    assert list(runs["vtype.mass"]) == [1500, 1500, 2200, 2200]
    assert list(runs["wind_speed_mps"]) == [0, 10, 0, 10]
    assert list(runs.columns[:4]) == ["run", "run_key", "vtype.mass", "wind_speed_mps"]
    assert list(vehicles.columns[:4]) == ["run", "run_key", "vtype.mass", "wind_speed_mps"]
    assert (runs["status"] == "ok").all() and runs["error"].isna().all()
    assert len(vehicles) == runs["vehicles"].sum() > 0
    by = {k: g.set_index("vehicle_id") for k, g in vehicles.groupby(["vtype.mass", "wind_speed_mps"])}
    light, heavy = by[(1500, 0)], by[(2200, 0)]
    # SUMO's car following does not use the mass: the same traffic, the same distances
    assert_allclose(heavy["distance_m"], light["distance_m"], rtol=0, atol=0)
    # rolling resistance c_r·m·g·cos θ is proportional to the mass on the same trajectory
    # (chapter eq. 4.2), so its energy scales by 2200/1500 vehicle by vehicle
    driven = light["roll_wh"] > 0
    assert driven.sum() > 10
    assert_allclose(heavy["roll_wh"][driven] / light["roll_wh"][driven], 2200 / 1500, rtol=1e-9)
    # the wind changes the aerodynamic energy and nothing of the traffic
    windy = by[(1500, 10)]
    assert_allclose(windy["distance_m"], light["distance_m"], rtol=0, atol=0)
    assert (windy["aero_wh"] - light["aero_wh"]).abs().max() > 0.1
    summary = json.loads((out / "sweep.json").read_text())
    assert summary["ok"] == 4 and summary["failed"] == 0
    for axis in ("vtype.mass", "wind_speed_mps"):
        assert (out / "figures" / f"energy_per_km_{axis}.png").stat().st_size > 10_000
    assert len(list((out / "store").glob("*.parquet"))) == 4


@pytest.mark.sumo
def test_the_demand_axis_replaces_the_route_files(tmp_path, engine):
    spec = write_spec(tmp_path, "end = 120\n[demand]\nroutes = [\"background_light.rou.xml\", "
                                "\"background_heavy.rou.xml\"]\n")
    out = tmp_path / "out"
    run_sweep(spec_mod.load(spec), out, engine=engine)
    runs = pd.read_csv(out / "runs.csv").set_index("routes")
    vehicles = pd.read_parquet(out / "vehicles.parquet")
    # the vehicles of each run are those its route file departs by then (SUMO's ids)
    for name in ("background_light.rou.xml", "background_heavy.rou.xml"):
        ids = set(vehicles.loc[vehicles["routes"] == name, "vehicle_id"])
        departing = {v.get("id") for v in ET.parse(HILLTOWN / name).getroot().iter("vehicle")
                     if float(v.get("depart")) < 120}
        assert ids and ids <= departing and len(ids) >= 0.9 * len(departing)
    assert runs.loc["background_heavy.rou.xml", "vehicles"] > runs.loc["background_light.rou.xml", "vehicles"]


@pytest.mark.sumo
def test_a_failing_run_is_reported_and_the_others_complete(tmp_path, engine):
    # a mass the model refuses, an acceleration SUMO refuses, and two good runs
    spec = write_spec(tmp_path, "end = 20\nzip = [[\"vtype.mass\", \"vtype.accel\"]]\n"
                                "[vtype]\nmass = [1500, -5, 1600, 1700]\naccel = [2.6, 2.6, -1, 2.0]\n")
    out = tmp_path / "out"
    result = run_sweep(spec_mod.load(spec), out, engine=engine)
    runs = pd.read_csv(out / "runs.csv").set_index("run")
    assert list(runs["status"]) == ["ok", "failed", "failed", "ok"]
    assert "parameter 'mass': the mass must be positive, got -5 kg" in runs.loc[1, "error"]
    assert f"{HILLTOWN / 'vtypes.add.xml'} (as the run changed it)" in runs.loc[1, "error"]
    assert "SUMO could not start" in runs.loc[2, "error"] and "accel" in runs.loc[2, "error"]
    assert runs.loc[[0, 3], "vehicles"].min() > 0
    assert set(pd.read_parquet(out / "vehicles.parquet")["run"]) == {0, 3}
    assert sorted(result.errors) == [1, 2]
    # the failed runs are not stored: a new attempt runs them again
    assert len(list((out / "store").glob("*.parquet"))) == 2


@pytest.mark.filterwarnings("ignore::pytest.PytestUnraisableExceptionWarning")  # (the point)
def test_a_ctrl_c_inside_a_gc_callback_is_not_lost():
    """Python ignores an exception raised in a garbage-collection callback (distributed
    registers one): the KeyboardInterrupt of a SIGINT that arrives there is swallowed,
    and the sweep would run on (seen once in CI). Engine.map notes the signal as well."""
    import gc

    from roadload.study.engine import _sigint_noted

    def in_gc(phase, info):
        if phase == "start":
            signal.raise_signal(signal.SIGINT)

    before = signal.getsignal(signal.SIGINT)
    with _sigint_noted() as noted:
        gc.callbacks.append(in_gc)
        try:
            gc.collect()  # the KeyboardInterrupt is raised, and ignored, in the callback
        finally:
            gc.callbacks.remove(in_gc)
    assert noted == [signal.SIGINT]
    assert signal.getsignal(signal.SIGINT) is before


@pytest.mark.sumo
def test_resume_after_an_interrupted_sweep(tmp_path, engine):
    spec = write_spec(tmp_path, "end = 60\nseeds = [1, 2, 3, 4, 5, 6]\n")
    out = tmp_path / "out"
    # Ctrl-C on a terminal: SIGINT to the whole process group, as soon as a run is stored
    proc = subprocess.Popen([sys.executable, "-m", "roadload.cli.main", "sweep", str(spec), "--out",
                             str(out), "--jobs", "2"], start_new_session=True,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    t0 = time.monotonic()
    while not glob.glob(str(out / "store" / "*.parquet")) and time.monotonic() - t0 < 120:
        time.sleep(0.05)
    os.killpg(proc.pid, signal.SIGINT)
    stdout, stderr = proc.communicate(timeout=120)
    assert proc.returncode == 130, stderr
    assert "Traceback" not in stderr
    stored = {p.name: p.stat().st_mtime_ns for p in (out / "store").glob("*.parquet")}
    runs = pd.read_csv(out / "runs.csv")
    assert 1 <= len(stored) < 6
    assert (runs["status"] == "ok").sum() == len(stored)
    assert set(runs["status"]) <= {"ok", "not run"}
    assert json.loads((out / "sweep.json").read_text())["status"] == "partial"
    # the same sweep again runs only the others and keeps the stored files as they were
    result = run_sweep(spec_mod.load(spec), out, engine=engine)
    assert result.stored_before == len(stored)
    assert set(result.status.values()) == {"ok"}
    assert {p.name: p.stat().st_mtime_ns for p in (out / "store").glob("*.parquet")
            if p.name in stored} == stored
    assert len(list((out / "store").glob("*.parquet"))) == 6
    assert sorted(pd.read_parquet(out / "vehicles.parquet")["run"].unique()) == list(range(6))


@pytest.mark.sumo
def test_the_same_tables_with_one_and_with_two_workers(tmp_path, engine):
    spec = write_spec(tmp_path, "end = 30\nseeds = [1, 2, 3]\n[vtype]\nmass = [1500, 2000]\n")
    sweep = spec_mod.load(spec)
    run_sweep(sweep, tmp_path / "two", engine=engine)
    run_sweep(sweep, tmp_path / "one", jobs=1, progress=False)
    a = pd.read_parquet(tmp_path / "one" / "vehicles.parquet")
    b = pd.read_parquet(tmp_path / "two" / "vehicles.parquet")
    assert len(a) > 0
    pd.testing.assert_frame_equal(a, b)
    ra = pd.read_csv(tmp_path / "one" / "runs.csv").drop(columns="wall_s")
    rb = pd.read_csv(tmp_path / "two" / "runs.csv").drop(columns="wall_s")
    pd.testing.assert_frame_equal(ra, rb)


# ------------------------------------------------------------------ the engine itself
def _crash_or_square(x):
    if x < 0:
        os._exit(3)   # a worker process dying, as when SUMO crashes
    return x * x


def _hold(seconds):
    t0 = time.time()
    time.sleep(seconds)
    return os.getpid(), t0, time.time()


def test_a_dead_worker_fails_its_task_once_and_the_others_finish(engine):
    import cloudpickle

    cloudpickle.register_pickle_by_value(sys.modules[__name__])
    try:
        outcomes = engine.run(_crash_or_square, [2, -1, 3, 4])
    finally:
        cloudpickle.unregister_pickle_by_value(sys.modules[__name__])
    assert [o.ok for o in outcomes] == [True, False, True, True]
    assert [o.value for o in outcomes if o.ok] == [4, 9, 16]
    assert "worker process died" in outcomes[1].error


def test_one_task_at_a_time_per_process_on_a_cluster_with_threads():
    """On someone's cluster whose workers have several threads, a process still runs one
    simulation at a time (libsumo)."""
    import cloudpickle
    from distributed import LocalCluster

    with LocalCluster(n_workers=1, threads_per_worker=3, processes=True, dashboard_address=":0",
                      silence_logs=40) as cluster:
        cloudpickle.register_pickle_by_value(sys.modules[__name__])
        try:
            with Engine(scheduler=cluster.scheduler_address, progress=False) as e:
                outcomes = e.run(_hold, [0.3] * 4)
        finally:
            cloudpickle.unregister_pickle_by_value(sys.modules[__name__])
    spans = sorted(o.value[1:] for o in outcomes)
    assert len({o.value[0] for o in outcomes}) == 1
    assert all(b[0] >= a[1] for a, b in zip(spans, spans[1:]))


def test_an_unreachable_scheduler_is_one_line():
    import dask

    with dask.config.set({"distributed.comm.timeouts.connect": "1s"}), pytest.raises(UserError, match="cannot reach the Dask scheduler at tcp://127.0.0.1:9"):
        with Engine(scheduler="tcp://127.0.0.1:9") as e:
            e.run(abs, [1])


@pytest.mark.sumo
def test_compare_on_the_engine_gives_the_trips_of_the_runs_done_directly():
    from roadload.compare.engine import CompareOptions, _run_task, execute, plan

    p = plan(CompareOptions(config=TEST_CFG, strategies=("shortest", "eco-static"), replications=1,
                            jobs=2, seed=3, end_s=200, progress=False))
    direct = [_run_task(t) for t in p.tasks]
    result = execute(p)
    trips = [t for r in direct for t in r["trips"]]
    order = {"shortest": 0, "eco-static": 1}
    trips.sort(key=lambda t: (t["demand"], t["od"], order[t["strategy"]], t["replication"], t["vehicle"]))
    assert len(trips) > 0
    assert pd.DataFrame(result.trips).equals(pd.DataFrame(trips))


@pytest.mark.parametrize("axis, label", [
    ("vtype.mass", "vtype.mass [kg]"), ("vtype.device.battery.capacity", "vtype.device.battery.capacity [Wh]"),
    ("vtype.maxSpeed", "vtype.maxSpeed [m/s]"), ("vtype.roadload.cgHeight", "vtype.roadload.cgHeight [m]"),
    ("vtype.maximumPower", "vtype.maximumPower [W]"), ("wind_speed_mps", "wind_speed_mps [m/s]"),
    ("temperature_c", "temperature_c [°C]"), ("seed", "seed"), ("vtype.airDragCoefficient", "vtype.airDragCoefficient"),
])
def test_the_sweep_figures_give_each_axis_its_unit(tmp_path, monkeypatch, axis, label):
    import matplotlib.figure
    import pandas as pd

    from roadload.study import sweep as sw

    runs = pd.DataFrame({"run": [0, 1], "run_key": ["a", "b"], axis: [1.0, 2.0],
                         "status": ["ok", "ok"], "wh_per_km": [150.0, 160.0]})
    vehicles = pd.DataFrame({axis: [1.0, 2.0], "distance_m": [1000.0, 1000.0],
                             "battery_wh": [150.0, 160.0], "wh_per_km": [150.0, 160.0]})
    seen = []
    monkeypatch.setattr(matplotlib.figure.Figure, "savefig",
                        lambda fig, path, **kw: seen.append(fig.axes[0].get_xlabel()))
    sw.energy_figure(vehicles, runs, axis, tmp_path / "f.png")
    assert seen == [label]
