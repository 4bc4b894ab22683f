#!/usr/bin/env python3
"""Writes the bad-input corpus of tests/cli/bad_input_test.cpp (issue 27, item 7).

Every case is one freerun command on one defect, derived from a valid file of cases/ or
tests/ by one change. index.json lists them: the arguments (paths relative to the source
tree; {tmp} is a fresh folder per case holding a regular file `a-file`, {out} is
{tmp}/out), the substrings the message must hold (the file and the key, or the option),
the paths that must not exist afterwards, and optionally "needs": a named capability the
case waits for (skipped unless FREERUN_BAD_INPUT_ALL=1); no case needs one today.

Run from the source tree: python3 tests/cli/data/bad-input/make_corpus.py BUILD/freerun
(the binary writes the captive records the record cases damage).
"""
import copy
import json
import os
import shutil
import subprocess
import sys

ROOT = os.path.dirname(os.path.abspath(__file__))
SRC = os.path.abspath(os.path.join(ROOT, "../../../.."))
REL = os.path.relpath(ROOT, SRC)  # tests/cli/data/bad-input
cases = []


def src(p):
    return os.path.join(SRC, p)


def load(p):
    with open(src(p)) as f:
        return json.load(f)


def rel_ref(group, target):
    """A reference from a file in ROOT/group to the source path `target`."""
    return os.path.relpath(src(target), os.path.join(ROOT, group))


def write(group, name, obj=None, text=None):
    os.makedirs(os.path.join(ROOT, group), exist_ok=True)
    path = os.path.join(ROOT, group, name)
    with open(path, "w") as f:
        f.write(text if text is not None else json.dumps(obj, indent=1) + "\n")
    return f"{REL}/{group}/{name}"


def case(cid, args, expect, needs=None, absent=None, note=None):
    c = {"id": cid, "args": args, "expect": expect}
    if needs:
        c["needs"] = needs
    if absent:
        c["absent"] = absent
    if note:
        c["note"] = note
    cases.append(c)


def mutate(obj, path, value=None, delete=False):
    o = copy.deepcopy(obj)
    keys = path.strip("/").split("/")
    t = o
    for k in keys[:-1]:
        t = t[int(k)] if isinstance(t, list) else t[k]
    if delete:
        del t[keys[-1]]
    else:
        t[int(keys[-1]) if isinstance(t, list) else keys[-1]] = value
    return o


def generic(group, base, stem, command, key_present):
    """The defects every JSON loader must report: empty, truncated, not an object, the
    wrong file type, an unknown key, the strict reader's classes."""
    text = json.dumps(base, indent=1)
    f = write(group, f"{stem}-empty.json", text="")
    case(f"{group}/{stem}-empty", command(f), [f"{stem}-empty.json", "line 1"])
    f = write(group, f"{stem}-truncated.json", text=text[: len(text) // 2])
    case(f"{group}/{stem}-truncated", command(f), [f"{stem}-truncated.json", "line"])
    f = write(group, f"{stem}-array.json", text="[" + text + "]")
    case(f"{group}/{stem}-array", command(f), [f"{stem}-array.json"])
    f = write(group, f"{stem}-wrong-type.json", mutate(base, "/freerun", "something_else"))
    case(f"{group}/{stem}-wrong-type", command(f), [f"{stem}-wrong-type.json", "freerun"])
    o = copy.deepcopy(base)
    o[key_present + "x"] = o[key_present]
    f = write(group, f"{stem}-unknown-key.json", o)
    case(f"{group}/{stem}-unknown-key", command(f), [f"{stem}-unknown-key.json", key_present + "x"])
    # the strict reader's classes
    dup = text.replace('{\n', '{\n "' + key_present + '": ' + json.dumps(base[key_present]) + ',\n', 1)
    f = write(group, f"{stem}-duplicate-key.json", text=dup)
    case(f"{group}/{stem}-duplicate-key", command(f), [f"{stem}-duplicate-key.json", key_present],
         )
    f = write(group, f"{stem}-deep.json", text='{"freerun": ' + "[" * 5000 + "]" * 5000 + "}")
    case(f"{group}/{stem}-deep", command(f), [f"{stem}-deep.json"])
    f = write(group, f"{stem}-1e400.json", text=text.replace('"freerun"', '"huge_number": 1e400, "freerun"', 1))
    case(f"{group}/{stem}-1e400", command(f), [f"{stem}-1e400.json", "line"])
    f = f"{REL}/{group}/no-such-{stem}.json"
    case(f"{group}/{stem}-missing-file", command(f), [f"no-such-{stem}.json", "no such file"])
    case(f"{group}/{stem}-directory", command(f"{REL}/{group}"), [f"{REL}/{group}", "a directory"])


def main(binary):
    for d in os.listdir(ROOT):
        if os.path.isdir(os.path.join(ROOT, d)):
            shutil.rmtree(os.path.join(ROOT, d))
    remus_v = "cases/remus100/vehicle.json"
    remus_c = "cases/remus100/coefficients-prestero.json"
    remus_turn = "cases/remus100/manoeuvres/turn-port-15.json"
    remus_zig = "cases/remus100/manoeuvres/zigzag-10-10.json"

    # ---- vehicle
    g = "vehicle"
    v = load(remus_v)
    v["coefficients"] = rel_ref(g, remus_c)
    sim = lambda f: ["simulate", f, remus_turn, "-o", "{out}"]
    generic(g, v, "vehicle", sim, "mass_kg")
    for key, value, expect, needs in [
        ("/mass_kg", "heavy", "/mass_kg", None),
        ("/mass_kg", -30.0, "/mass_kg", None),
        ("/mass_kg", 0.0, "/mass_kg", None),
        ("/reference_length_m", 0.0, "/reference_length_m", None),
        ("/reference_length_m", -1.33, "/reference_length_m", None),
        ("/water_density_kgpm3", -1030.0, "/water_density_kgpm3", None),
        ("/gravity_mps2", 0.0, "/gravity_mps2", None),
        ("/cg_m", [0.0, 0.0], "/cg_m", None),
        ("/cg_m", "middle", "/cg_m", None),
        ("/inertia/Ixx_kgm2", -0.177, "/inertia", None),
        ("/inertia/Izz_kgm2", "big", "/inertia/Izz_kgm2", None),
        ("/hull/form", "cigar", "/hull/form", None),
        ("/hull/length_m", -1.0, "/hull/length_m", None),
        ("/stern/configuration", "star", "/stern/configuration", None),
        ("/stern/angle_limit_deg", -30.0, "/stern/angle_limit_deg", None),
        ("/stern/rate_limit_degps", 0.0, "/stern/rate_limit_degps", None),
        ("/servo_time_constant_s", -0.05, "/servo_time_constant_s", None),
        ("/autopilot/Py_degpm", "ten", "/autopilot/Py_degpm", None),
        ("/inertia_about", "keel", "/inertia_about", None),
        ("/buoyancy_N", "light", "/buoyancy_N", None),
        ("/name", 7, "/name", None),
    ]:
        stem = "v" + key.replace("/", "-") + "-" + str(value).replace(" ", "").replace("[", "").replace("]", "").replace(",", "_")
        f = write(g, stem + ".json", mutate(v, key, value))
        cmd = ["check", f] if len(cases) % 2 else sim(f)
        case(f"{g}/{stem}", cmd, [stem + ".json", expect], needs=needs)
    for key in ["/reference_length_m", "/mass_kg", "/inertia", "/stern", "/name", "/nose_x_m",
                "/cg_m", "/autopilot/Pz_degpm", "/inertia/Iyy_kgm2"]:
        stem = "v-no" + key.replace("/", "-")
        f = write(g, stem + ".json", mutate(v, key, delete=True))
        case(f"{g}/{stem}", sim(f), [stem + ".json", key.rsplit("/", 1)[-1]])
    f = write(g, "v-coefficients-missing.json", mutate(v, "/coefficients", "no-such-coefficients.json"))
    case(f"{g}/v-coefficients-missing", sim(f), ["v-coefficients-missing.json", "coefficients", "no-such-coefficients.json", "no such file"])
    case(f"{g}/v-coefficients-missing-check", ["check", f], ["v-coefficients-missing.json", "coefficients", "no such file"])
    f = write(g, "v-coefficients-dir.json", mutate(v, "/coefficients", "."))
    case(f"{g}/v-coefficients-dir", sim(f), ["v-coefficients-dir.json", "coefficients", "a directory"])
    f = write(g, "v-coefficients-bb2.json", mutate(v, "/coefficients", rel_ref(g, "cases/bb2/coefficients-provisional.json")))
    case(f"{g}/v-coefficients-other-vehicle", sim(f), ["coefficients-provisional.json", "/reference_length_m"])
    case(f"{g}/v-coefficients-other-vehicle-check", ["check", f], ["coefficients-provisional.json", "/reference_length_m"])

    # ---- manoeuvre
    g = "manoeuvre"
    m = load(remus_turn)
    simm = lambda f: ["simulate", remus_v, f, "-o", "{out}"]
    generic(g, m, "manoeuvre", simm, "duration_s")
    for key, value, expect, needs in [
        ("/type", "loop", "/type", None),
        ("/type", 3, "/type", None),
        ("/duration_s", -120.0, "/duration_s", None),
        ("/duration_s", 0.0, "/duration_s", None),
        ("/duration_s", "long", "/duration_s", None),
        ("/output_interval_s", 0.0, "/output_interval_s", None),
        ("/output_interval_s", -0.05, "/output_interval_s", None),
        ("/execute_time_s", -5.0, "/execute_time_s", None),
        ("/initial/speed_mps", -1.5, "/initial/speed_mps", None),
        ("/initial/speed_mps", 0.0, "/initial/speed_mps", None),
        ("/initial/depth_m", -5.0, "/initial/depth_m", None),
        ("/turning_circle/rudder_deg", 45.0, "/turning_circle/rudder_deg", None),
        ("/turning_circle/rudder_deg", "hard", "/turning_circle/rudder_deg", None),
        ("/turning_circle/direction", "up", "/turning_circle/direction", None),
        ("/propulsion/mode", "sails", "/propulsion/mode", None),
        ("/propulsion/mode", "rpm_for_speed", "/propulsion/mode", None),
        ("/propulsion/thrust_N", "strong", "/propulsion/thrust_N", None),
        ("/name", "", "/name", None),
        ("/name", 15, "/name", None),
        ("/duration_s", 1e300, "/duration_s", None),
    ]:
        stem = "m" + key.replace("/", "-") + "-" + str(value).replace(" ", "")
        f = write(g, stem + ".json", mutate(m, key, value))
        case(f"{g}/{stem}", simm(f), [stem + ".json", expect], needs=needs)
        if value in (45.0, "rpm_for_speed"):
            case(f"{g}/{stem}-check", ["check", remus_v, f], [stem + ".json", expect.rsplit("/", 1)[0] + "/"])
    for key in ["/type", "/initial", "/duration_s", "/turning_circle", "/initial/speed_mps", "/propulsion"]:
        stem = "m-no" + key.replace("/", "-")
        f = write(g, stem + ".json", mutate(m, key, delete=True))
        case(f"{g}/{stem}", simm(f), [stem + ".json", key.rsplit("/", 1)[-1]])
    z = load(remus_zig)
    for key, value in [("/zigzag/rudder_deg", 40.0), ("/zigzag/rudder_deg", "x")]:
        stem = "z" + key.replace("/", "-") + "-" + str(value)
        f = write(g, stem + ".json", mutate(z, key, value))
        case(f"{g}/{stem}", simm(f), [stem + ".json", key])
    j = mutate(m, "/jam", {"plane": "no_such_plane", "angle_deg": 5.0, "time_s": 1.0})
    f = write(g, "m-jam-plane.json", j)
    case(f"{g}/m-jam-plane", simm(f), ["m-jam-plane.json", "/jam/plane"])
    case(f"{g}/m-jam-plane-check", ["check", remus_v, f], ["m-jam-plane.json", "/jam/plane"])
    f = write(g, "m-same-name.json", mutate(load(remus_zig), "/name", m["name"]))
    case(f"{g}/m-duplicate-names", ["simulate", remus_v, remus_turn, f, "-o", "{out}"], ["m-same-name.json", "/name", m["name"]])

    # ---- coefficients
    g = "coefficients"
    c = load(remus_c)
    simc = lambda f: ["simulate", remus_v, remus_turn, "--coefficients", f, "-o", "{out}"]
    generic(g, c, "coefficients", simc, "reference_length_m")
    first = next(iter(c["terms"]))
    for key, value, expect, needs in [
        ("/reference_length_m", 3.826, "/reference_length_m", "simulate"),
        ("/reference_length_m", -1.33, "/reference_length_m", None),
        ("/form", "imperial", "/form", None),
        (f"/terms/{first}/value", "big", f"/terms/{first}/value", None),
        (f"/terms/{first}/std_error", -0.1, f"/terms/{first}/std_error", None),
        ("/terms/Xnonsense", {"value": 1.0}, "/terms/Xnonsense", None),
        ("/terms", [], "/terms", None),
        ("/density_kgpm3", -1030.0, "/density_kgpm3", None),
        ("/plane_sign_convention", "upside", "/plane_sign_convention", None),
    ]:
        stem = "c" + key.replace("/", "-") + "-" + str(value).replace(" ", "").replace("{", "").replace("}", "").replace(":", "").replace("'", "")
        f = write(g, stem + ".json", mutate(c, key, value))
        use_simulate = needs == "simulate" or len(cases) % 2
        needs = None if needs == "simulate" else needs
        case(f"{g}/{stem}", simc(f) if use_simulate else ["check", f], [stem + ".json", expect], needs=needs)
    for key in ["/reference_length_m", "/terms", f"/terms/{first}/value"]:
        stem = "c-no" + key.replace("/", "-")
        f = write(g, stem + ".json", mutate(c, key, delete=True))
        case(f"{g}/{stem}", simc(f), [stem + ".json", key.rsplit("/", 1)[-1]])
    case(f"{g}/c-option-missing", simc(f"{REL}/{g}/no-such.json"), ["--coefficients", "no-such.json", "no such file"])
    case(f"{g}/c-option-directory", simc(f"{REL}/{g}"), ["--coefficients", "a directory"])

    # ---- sweep
    g = "sweep"
    s = {"freerun": "sweep", "vehicle": rel_ref(g, remus_v), "coefficients": rel_ref(g, remus_c),
         "manoeuvre": rel_ref(g, remus_turn), "parameters": {"/turning_circle/rudder_deg": [10, 15]}}
    sw = lambda f: ["sweep", f, "-o", "{out}"]
    generic(g, s, "sweep", sw, "vehicle")
    for stem, obj, expect in [
        ("s-rudder-beyond-limit", mutate(s, "/parameters", {"/turning_circle/rudder_deg": [10, 45]}),
         ["s-rudder-beyond-limit.json", "/parameters//turning_circle/rudder_deg/1"]),
        ("s-speed-negative", mutate(s, "/parameters", {"/initial/speed_mps": [1.5, -1.0]}),
         ["s-speed-negative.json", "/parameters//initial/speed_mps/1"]),
        ("s-duration-zero", mutate(s, "/parameters", {"/duration_s": [0]}),
         ["s-duration-zero.json", "/parameters//duration_s/0"]),
        ("s-vehicle-mass-negative", mutate(s, "/parameters", {"vehicle:/mass_kg": [30.0, -1.0]}),
         ["s-vehicle-mass-negative.json", "/parameters/vehicle:/mass_kg/1"]),
        ("s-no-such-key", mutate(s, "/parameters", {"/turning_circle/no_such": [1]}),
         ["s-no-such-key.json", "/parameters//turning_circle/no_such"]),
        ("s-bad-pointer", mutate(s, "/parameters", {"turning_circle": [1]}), ["s-bad-pointer.json", "/parameters/turning_circle"]),
        ("s-empty-values", mutate(s, "/parameters", {"/turning_circle/rudder_deg": []}),
         ["s-empty-values.json", "/turning_circle/rudder_deg"]),
        ("s-string-values", mutate(s, "/parameters", {"/turning_circle/rudder_deg": ["ten"]}),
         ["s-string-values.json", "/turning_circle/rudder_deg"]),
        ("s-no-parameters", mutate(s, "/parameters", {}), ["s-no-parameters.json", "/parameters"]),
        ("s-vehicle-missing", mutate(s, "/vehicle", "no-such-vehicle.json"), ["s-vehicle-missing.json", "vehicle", "no-such-vehicle.json"]),
        ("s-vehicle-directory", mutate(s, "/vehicle", "."), ["s-vehicle-directory.json", "vehicle", "a directory"]),
        ("s-manoeuvre-missing", mutate(s, "/manoeuvre", "no-such-manoeuvre.json"), ["s-manoeuvre-missing.json", "manoeuvre", "no such file"]),
        ("s-coefficients-missing", mutate(s, "/coefficients", "no-such-c.json"), ["s-coefficients-missing.json", "coefficients", "no such file"]),
        ("s-coefficients-bb2", mutate(s, "/coefficients", rel_ref(g, "cases/bb2/coefficients-provisional.json")),
         ["coefficients-provisional.json", "/reference_length_m"]),
        ("s-parameters-array", mutate(s, "/parameters", [1, 2]), ["s-parameters-array.json", "parameters"]),
    ]:
        f = write(g, stem + ".json", obj)
        case(f"{g}/{stem}", sw(f), expect)
        if stem in ("s-rudder-beyond-limit", "s-vehicle-missing"):
            case(f"{g}/{stem}-check", ["check", f], expect)
    f = write(g, "sweep-ok.json", s)
    case(f"{g}/sweep-threads-text", ["sweep", f, "-j", "many", "-o", "{out}"], ["--threads", "many"])
    case(f"{g}/sweep-integrator", ["sweep", f, "--integrator", "euler-forward", "-o", "{out}"], ["--integrator", "euler-forward"])
    case(f"{g}/sweep-output-is-file", ["sweep", f, "-o", "{tmp}/a-file"], ["a-file", "-o", "a file"])
    case(f"{g}/sweep-output-under-file", ["sweep", f, "-o", "{tmp}/a-file/out"], ["a-file", "-o", "is a file"])

    # ---- captive programme (and `freerun captive --model rom`)
    g = "programme"
    prog_src = "tests/cli/data/pipeline-spheroid/programme.json"
    coeff_sph = "tests/cli/data/pipeline-spheroid/coefficients-base.json"
    p = load(prog_src)
    cap = lambda f: ["captive", "--model", "rom", f, "--coefficients", coeff_sph, "-o", "{out}"]
    generic(g, p, "programme", cap, "name")
    tkey = "tests"
    for stem, obj, expect, needs in [
        ("p-tests-empty", mutate(p, "/tests", []), ["p-tests-empty.json", "/tests"], None),
        ("p-tests-object", mutate(p, "/tests", {}), ["p-tests-object.json", "/tests"], None),
        ("p-test-type", mutate(p, "/tests/0/type", "spin"), ["p-test-type.json", "/tests/0/type"], None),
        ("p-test-type-number", mutate(p, "/tests/0/type", 1), ["p-test-type-number.json", "/tests/0/type"], None),
        ("p-no-tests", mutate(p, "/tests", delete=True), ["p-no-tests.json", "tests"], None),
        ("p-extends-missing", dict(p, extends="no-such-base.json"), ["p-extends-missing.json", "/extends", "no-such-base.json", "no such file"], None),
        ("p-extends-directory", dict(p, extends="."), ["p-extends-directory.json", "/extends", "a directory"], None),
        ("p-extends-number", dict(p, extends=3), ["p-extends-number.json", "/extends"], None),
        ("p-reference-length-zero", mutate(p, "/reference_length_m", 0.0) if "reference_length_m" in p else dict(p, reference_length_m=0.0),
         ["p-reference-length-zero.json", "reference_length_m"], None),
    ]:
        f = write(g, stem + ".json", obj)
        case(f"{g}/{stem}", cap(f), expect, needs=needs)
    t0 = p["tests"][0]
    for k, val in t0.items():
        if isinstance(val, (int, float)) and not isinstance(val, bool) and k.endswith(("_mps", "_s", "_deg", "_Hz", "_m")):
            stem = f"p-test0-{k}-text"
            f = write(g, stem + ".json", mutate(p, f"/tests/0/{k}", "text"))
            case(f"{g}/{stem}", cap(f), [stem + ".json", f"/tests/0/{k}"])
            if k.endswith("_mps"):
                stem = f"p-test0-{k}-negative"
                f = write(g, stem + ".json", mutate(p, f"/tests/0/{k}", -abs(val) - 1))
                case(f"{g}/{stem}", cap(f), [stem + ".json", "/tests/0/" + k])
    f = write(g, "programme-ok.json", p)
    case(f"{g}/captive-noise-negative", ["captive", "--model", "rom", f, "--coefficients", coeff_sph, "--noise", "-0.1", "-o", "{out}"], ["--noise"])
    case(f"{g}/captive-noise-text", ["captive", "--model", "rom", f, "--coefficients", coeff_sph, "--noise", "lots", "-o", "{out}"], ["--noise"])
    case(f"{g}/captive-noise-reference", ["captive", "--model", "rom", f, "--coefficients", coeff_sph, "--noise-reference", "sky", "-o", "{out}"], ["--noise-reference"])
    case(f"{g}/captive-model", ["captive", "--model", "cfd", f, "--coefficients", coeff_sph, "-o", "{out}"], ["--model"])
    case(f"{g}/captive-no-output", ["captive", "--model", "rom", f, "--coefficients", coeff_sph], ["--output"])
    case(f"{g}/captive-coefficients-missing", ["captive", "--model", "rom", f, "--coefficients", "no-such.json", "-o", "{out}"], ["--coefficients", "no-such.json"])
    case(f"{g}/captive-coefficients-remus", ["captive", "--model", "rom", f, "--coefficients", remus_c, "-o", "{out}"], ["coefficients-prestero.json", "/reference_length_m"])
    case(f"{g}/captive-output-is-file", ["captive", "--model", "rom", f, "--coefficients", coeff_sph, "-o", "{tmp}/a-file"], ["a-file", "-o", "a file"])

    # ---- captive records (`freerun identify`)
    g = "records"
    good = os.path.join(ROOT, g, "good")
    os.makedirs(os.path.join(ROOT, g), exist_ok=True)
    subprocess.run([binary, "captive", "--model", "rom", prog_src, "--coefficients", coeff_sph, "-o", f"{REL}/{g}/good"],
                   check=True, stdout=subprocess.DEVNULL, cwd=SRC)
    names = sorted(x[:-5] for x in os.listdir(good) if x.endswith(".json") and x != "campaign.json")
    # three records are enough for the defects, and keep the corpus small
    for n in names[3:]:
        os.remove(os.path.join(good, n + ".json"))
        os.remove(os.path.join(good, n + ".csv"))
    names = names[:3]
    with open(os.path.join(good, "campaign.json")) as fh:
        camp = json.load(fh)
    camp["records"] = names
    camp.pop("programme", None)
    with open(os.path.join(good, "campaign.json"), "w") as fh:
        json.dump(camp, fh, indent=1)
    # the records hold absolute or run-relative paths: keep the sidecars as written (csv relative)
    vehicle_sph = "cases/spheroid/vehicle.json"
    ident = lambda d, *extra: ["identify", d, "--vehicle", vehicle_sph, "-o", "{out}", *extra]

    def damaged(stem, change, expect):
        d = os.path.join(ROOT, g, stem)
        shutil.copytree(good, d)
        change(d)
        case(f"{g}/{stem}", ident(f"{REL}/{g}/{stem}"), expect)

    n0 = names[0]

    def truncate(path, frac=0.5):
        with open(path) as fh:
            t = fh.read()
        with open(path, "w") as fh:
            fh.write(t[: int(len(t) * frac)])

    def empty(path):
        open(path, "w").close()

    # a record 4 lines long is enough for the CSV defects
    for n in names:
        with open(os.path.join(good, n + ".csv")) as fh:
            lines = fh.read().split("\n")
        with open(os.path.join(good, n + ".csv"), "w") as fh:
            fh.write("\n".join(lines[:400]) + "\n")
    damaged("sidecar-empty", lambda d: empty(f"{d}/{n0}.json"), [f"{n0}.json", "line 1"])
    damaged("sidecar-truncated", lambda d: truncate(f"{d}/{n0}.json"), [f"{n0}.json", "line"])
    damaged("sidecar-missing", lambda d: os.remove(f"{d}/{n0}.json"), [f"{n0}.csv", "sidecar"])
    damaged("record-missing", lambda d: (os.remove(f"{d}/{n0}.json"), os.remove(f"{d}/{n0}.csv")),
            ["campaign.json", "/records", n0])
    damaged("csv-missing", lambda d: os.remove(f"{d}/{n0}.csv"), [f"{n0}.json", "csv", "no such file"])
    damaged("csv-empty", lambda d: empty(f"{d}/{n0}.csv"), [f"{n0}.csv", "line 1"])
    damaged("csv-truncated-mid-line", lambda d: truncate(f"{d}/{n0}.csv", 0.5), [f"{n0}.csv", "line"])
    damaged("csv-header-only", lambda d: truncate(f"{d}/{n0}.csv", 0.0001), [f"{n0}.csv"])

    def text_cell(d):
        with open(f"{d}/{n0}.csv") as fh:
            lines = fh.read().split("\n")
        cells = lines[3].split(",")
        cells[1] = "abc"
        lines[3] = ",".join(cells)
        with open(f"{d}/{n0}.csv", "w") as fh:
            fh.write("\n".join(lines))
    damaged("csv-text-cell", text_cell, [f"{n0}.csv", "line 4"])

    def drop_column(d):
        with open(f"{d}/{n0}.csv") as fh:
            lines = fh.read().rstrip("\n").split("\n")
        with open(f"{d}/{n0}.csv", "w") as fh:
            fh.write("\n".join(",".join(l.split(",")[:-1]) for l in lines) + "\n")
    damaged("csv-column-missing", drop_column, [f"{n0}.csv"])

    def sidecar_edit(key, value):
        def ch(d):
            with open(f"{d}/{n0}.json") as fh:
                j = json.load(fh)
            j[key] = value
            with open(f"{d}/{n0}.json", "w") as fh:
                json.dump(j, fh, indent=1)
        return ch
    damaged("sidecar-speed-negative", sidecar_edit("speed_mps", -1.0), [f"{n0}.json", "speed_mps"])
    damaged("sidecar-speed-text", sidecar_edit("speed_mps", "fast"), [f"{n0}.json", "speed_mps"])
    damaged("sidecar-vehicle", sidecar_edit("vehicle", "someone else"), [f"{n0}.json", "/vehicle"])
    damaged("sidecar-csv-directory", sidecar_edit("csv", "."), [f"{n0}.json", "csv", "a directory"])
    damaged("sidecar-test-missing", sidecar_edit("test", None), [f"{n0}.json", "test"])
    damaged("stray-csv", lambda d: shutil.copy(f"{d}/{n0}.csv", f"{d}/stray.csv"), ["stray.csv", "sidecar"])
    damaged("unfinished-write", lambda d: open(f"{d}/.freerun-incomplete", "w").write("an unfinished write: pid 1\nhost elsewhere\nsince 2026-01-01T00:00:00Z\n"),
            ["unfinished-write", "unfinished write"])
    empty_dir = os.path.join(ROOT, g, "empty-folder")
    os.makedirs(empty_dir)
    open(os.path.join(empty_dir, ".keep"), "w").close()
    case(f"{g}/empty-folder", ident(f"{REL}/{g}/empty-folder"), ["empty-folder", "captive-record sidecars"])
    gd = f"{REL}/{g}/good"
    case(f"{g}/identify-vehicle-missing", ["identify", gd, "--vehicle", "no-such-vehicle.json", "-o", "{out}"], ["--vehicle", "no-such-vehicle.json"])
    case(f"{g}/identify-vehicle-remus", ["identify", gd, "--vehicle", remus_v, "-o", "{out}"], ["/vehicle", "REMUS"])
    case(f"{g}/identify-drop-term", ident(gd, "--drop-term", "Xbogus"), ["--drop-term", "Xbogus"])
    case(f"{g}/identify-add-term", ident(gd, "--add-term", "Nbogus"), ["--add-term", "Nbogus"])
    case(f"{g}/identify-loss", ident(gd, "--loss", "square"), ["--loss", "square"])
    case(f"{g}/identify-numerical-uncertainty", ident(gd, "--numerical-uncertainty", "0.9"), ["--numerical-uncertainty", "0.9"])
    case(f"{g}/identify-reweight-passes", ident(gd, "--reweight-passes", "50"), ["--reweight-passes", "50"])
    case(f"{g}/identify-numerical-refits", ident(gd, "--numerical-refits", "1"), ["--numerical-refits"])
    case(f"{g}/identify-base-missing", ident(gd, "--base", "no-such-base.json"), ["--base", "no-such-base.json"])
    case(f"{g}/identify-base-remus", ident(gd, "--base", remus_c), ["coefficients-prestero.json", "/reference_length_m"])
    case(f"{g}/identify-output-directory", ["identify", gd, "--vehicle", vehicle_sph, "-o", "{tmp}"], ["-o", "a directory"])
    case(f"{g}/identify-report-directory", ident(gd, "--report", "{tmp}"), ["--report", "a directory"])
    case(f"{g}/identify-record-missing", ident(f"{REL}/{g}/no-such-record.json"), ["no-such-record.json", "no such file"])

    # ---- reference metrics and `freerun compare`
    g = "reference"
    r = load("cases/bb2/marin-turning.json")
    cmp = lambda f: ["check", f]
    generic(g, r, "reference", cmp, "name")
    for stem, obj, expect in [
        ("r-metric-text", mutate(r, "/manoeuvres/turn-port-20/advance_L", "long"), ["r-metric-text.json", "advance_L"]),
        ("r-manoeuvres-array", mutate(r, "/manoeuvres", []), ["r-manoeuvres-array.json", "manoeuvres"]),
        ("r-alias-number", mutate(r, "/aliases/turn-port-20-cfd", 20), ["r-alias-number.json", "turn-port-20-cfd"]),
    ]:
        f = write(g, stem + ".json", obj)
        case(f"{g}/{stem}", cmp(f), expect)
    f = write(g, "r-metric-text-compare.json", mutate(r, "/manoeuvres/turn-port-20/advance_L", "long"))
    case(f"{g}/compare-reference-bad", ["compare", f"{REL}/records/good", "--reference", f, "-o", "{out}"], ["r-metric-text-compare.json"])
    case(f"{g}/compare-run-missing", ["compare", f"{REL}/{g}/no-such-run", "-o", "{out}"], ["no-such-run"])
    case(f"{g}/compare-run-unfinished", ["compare", f"{REL}/records/unfinished-write", "-o", "{out}"], ["unfinished-write", "unfinished write"])
    case(f"{g}/compare-labels", ["compare", f"{REL}/records/good", "--label", "a", "--label", "b", "-o", "{out}"], ["--label"])
    case(f"{g}/compare-no-output", ["compare", f"{REL}/records/good"], ["--output"])

    # ---- pipeline (the bb2 dry-run level: the fast model only)
    g = "pipeline"
    pl = load("cases/bb2/pipeline.json")
    pl = {k: v for k, v in pl.items() if k != "levels"} | {"levels": {"dry-run": pl["levels"]["dry-run"]}}

    def rebase(obj, key_paths):
        for kp in key_paths:
            t = obj
            ks = kp.split("/")
            for k in ks[:-1]:
                t = t[k]
            val = t[ks[-1]]
            if isinstance(val, list):
                t[ks[-1]] = [rel_ref(g, os.path.join("cases/bb2", x)) for x in val]
            else:
                t[ks[-1]] = rel_ref(g, os.path.join("cases/bb2", val))
    lv = pl["levels"]["dry-run"]
    refs = ["vehicle", "reference", "levels/dry-run/captive/programme", "levels/dry-run/captive/coefficients",
            "levels/dry-run/manoeuvres"]
    if "identify" in lv and "base" in lv["identify"]:
        refs.append("levels/dry-run/identify/base")
    rebase(pl, refs)
    pipe = lambda f: ["pipeline", f, "--level", "dry-run", "-o", "{out}"]
    generic(g, pl, "pipeline", pipe, "name")
    L = "/levels/dry-run"
    m0 = pl["levels"]["dry-run"]["manoeuvres"][0]
    for stem, obj, expect, needs in [
        ("pl-noise-negative", mutate(pl, f"{L}/captive/noise", -0.1), [f"{L}/captive/noise"], None),
        ("pl-noise-text", mutate(pl, f"{L}/captive/noise", "some"), [f"{L}/captive/noise"], None),
        ("pl-drop-term", mutate(pl, f"{L}/identify", {"drop_terms": ["Xbogus"]}), [f"{L}/identify/drop_terms/0", "Xbogus"], None),
        ("pl-add-term", mutate(pl, f"{L}/identify", {"add_terms": ["Nbogus"]}), [f"{L}/identify/add_terms/0", "Nbogus"], None),
        ("pl-drop-terms-string", mutate(pl, f"{L}/identify", {"drop_terms": "Xuu"}), [f"{L}/identify/drop_terms"], None),
        ("pl-numerical-uncertainty", mutate(pl, f"{L}/identify", {"numerical_uncertainty": 0.9}), [f"{L}/identify/numerical_uncertainty"], None),
        ("pl-montecarlo-samples", mutate(pl, f"{L}/montecarlo", {"samples": -5}), [f"{L}/montecarlo/samples"], None),
        ("pl-montecarlo-samples-text", mutate(pl, f"{L}/montecarlo", {"samples": "many"}), [f"{L}/montecarlo/samples"], None),
        ("pl-manoeuvre-missing", mutate(pl, f"{L}/manoeuvres", ["no-such-manoeuvre.json"]), [f"{L}/manoeuvres/0", "no-such-manoeuvre.json"], None),
        ("pl-manoeuvre-directory", mutate(pl, f"{L}/manoeuvres", ["."]), [f"{L}/manoeuvres/0", "a directory"], None),
        ("pl-manoeuvre-twice", mutate(pl, f"{L}/manoeuvres", [m0, m0]), [f"{L}/manoeuvres/1"], None),
        ("pl-manoeuvres-empty", mutate(pl, f"{L}/manoeuvres", "x.json"), [f"{L}/manoeuvres"], None),
        ("pl-vehicle-missing", mutate(pl, "/vehicle", "no-such-vehicle.json"), ["/vehicle", "no-such-vehicle.json"], None),
        ("pl-vehicle-directory", mutate(pl, "/vehicle", "."), ["/vehicle", "a directory"], None),
        ("pl-reference-missing", mutate(pl, "/reference", "no-such-ref.json"), ["/reference", "no-such-ref.json"], None),
        ("pl-programme-missing", mutate(pl, f"{L}/captive/programme", "no-such-programme.json"), [f"{L}/captive/programme", "no-such-programme.json"], None),
        ("pl-coefficients-missing", mutate(pl, f"{L}/captive/coefficients", "no-such-c.json"), [f"{L}/captive/coefficients", "no-such-c.json"], None),
        ("pl-coefficients-remus", mutate(pl, f"{L}/captive/coefficients", rel_ref(g, remus_c)), ["coefficients-prestero.json", "/reference_length_m"], None),
        ("pl-engine", mutate(pl, f"{L}/captive/engine", "wind-tunnel"), [f"{L}/captive/engine"], None),
        ("pl-free-runs-engine", mutate(pl, f"{L}/free_runs", {"engine": "tank"}), [f"{L}/free_runs/engine"], None),
        ("pl-unknown-level-key", mutate(pl, f"{L}/captivex", {}), [f"{L}/captivex"], None),
        ("pl-base-missing", mutate(pl, f"{L}/identify", {"base": "no-such-base.json"}), [f"{L}/identify/base", "no-such-base.json"], None),
        ("pl-seed-negative", mutate(pl, f"{L}/captive/seed", -1), [f"{L}/captive/seed"], None),
    ]:
        f = write(g, stem + ".json", obj)
        case(f"{g}/{stem}", pipe(f), [stem + ".json"] + expect, needs=needs)
        if stem in ("pl-drop-term", "pl-manoeuvre-twice"):
            case(f"{g}/{stem}-check", ["check", f], [stem + ".json"] + expect)
    f = write(g, "pipeline-ok.json", pl)
    case(f"{g}/pipeline-level", ["pipeline", f, "--level", "no-such-level", "-o", "{out}"], ["pipeline-ok.json", "/levels", "no-such-level"])
    case(f"{g}/pipeline-output-is-file", ["pipeline", f, "--level", "dry-run", "-o", "{tmp}/a-file"], ["a-file", "--output", "a file"])

    # ---- CFD files: mesh spec, case, free-run and captive settings
    g = "cfd"
    sph = "tests/cli/data/pipeline-spheroid"
    ms = load(f"{sph}/cfd-mesh.json")
    mesh = lambda f: ["mesh", f, "--level", "medium", "-o", "{out}"]
    generic(g, ms, "mesh", mesh, "hull")
    for stem, obj, expect, needs in [
        ("mesh-hull", mutate(ms, "/hull", "bathtub"), ["/hull"], None),
        ("mesh-topology", mutate(ms, "/topology", "torus"), ["/topology"], None),
        ("mesh-upstream-negative", mutate(ms, "/upstream_m", -1.5), ["/upstream_m"], None),
        ("mesh-radius-zero", mutate(ms, "/radius_m", 0.0), ["/radius_m"], None),
        ("mesh-cells-body-zero", mutate(ms, "/medium/cells_body", 0), ["/medium/cells_body"], None),
        ("mesh-cells-normal-negative", mutate(ms, "/medium/cells_normal", -8), ["/medium/cells_normal"], None),
        ("mesh-cells-theta-two", mutate(ms, "/medium/cells_theta", 2), ["/medium/cells_theta"], None),
        ("mesh-cells-text", mutate(ms, "/medium/cells_body", "many"), ["/medium/cells_body"], None),
        ("mesh-huge", mutate(mutate(ms, "/medium/cells_body", 1000000), "/medium/cells_normal", 100000), ["cells_normal", "estimated"], None),
        ("mesh-cells-wrap", mutate(ms, "/medium/cells_theta", 4294967304), ["/medium/cells_theta"], None),
        ("mesh-first-cell", mutate(ms, "/first_cell", {"height_m": -0.02}), ["first_cell", "-0.02"], None),
        ("mesh-no-medium", mutate(ms, "/medium", delete=True), ["medium"], None),
        ("mesh-refinement-ratio", mutate(ms, "/refinement_ratio", 0.5), ["/refinement_ratio"], None),
    ]:
        f = write(g, stem + ".json", obj)
        case(f"{g}/{stem}", mesh(f), [stem + ".json"] + expect, needs=needs)
    f = write(g, "mesh-ok.json", ms)
    case(f"{g}/mesh-level", ["mesh", f, "--level", "huge", "-o", "{out}"], ["huge"])
    case(f"{g}/mesh-output-is-file", ["mesh", f, "--level", "medium", "-o", "{tmp}/a-file"], ["a-file", "-o", "a file"])
    case(f"{g}/memory-limit-text", ["--memory-limit", "lots", "mesh", f, "--level", "medium", "-o", "{out}"], ["--memory-limit", "lots"])
    case(f"{g}/memory-limit-small", ["--memory-limit", "1k", "mesh", f, "--level", "medium", "-o", "{out}"], ["mesh-ok.json", "cells_normal", "estimated", "--memory-limit 1k"])
    # cfd case: its output directory must stay unwritten
    cc = load(f"{sph}/cfd-captive-case.json")
    cc["mesh"]["path"] = rel_ref(g, f"{sph}/cfd-mesh.json")
    if "output" in cc:
        cc["output"]["directory"] = "never-written"
    never = f"{REL}/{g}/never-written"
    run = lambda f: ["cfd", "run", f]
    for stem, obj, expect, needs in [
        ("case-mesh-missing", mutate(cc, "/mesh/path", "no-such-mesh.json"), ["/mesh/path", "no-such-mesh.json"], None),
        ("case-mesh-directory", mutate(cc, "/mesh/path", "."), ["/mesh/path", "a directory"], None),
        ("case-mesh-kind", mutate(cc, "/mesh/kind", "lego"), ["/mesh/kind"], None),
        ("case-polymesh-missing", mutate(mutate(cc, "/mesh/kind", "polymesh"), "/mesh/path", "no-such-polymesh"), ["/mesh/path", "no-such-polymesh"], None),
        ("case-gmsh-missing", mutate(mutate(cc, "/mesh/kind", "gmsh"), "/mesh/path", "no-such.msh"), ["/mesh/path", "no-such.msh"], None),
        ("case-viscosity-negative", mutate(cc, "/fluid/kinematic_viscosity_m2ps", -1e-6), ["/fluid/kinematic_viscosity_m2ps"], None),
        ("case-density-text", mutate(cc, "/fluid/density_kgpm3", "water"), ["/fluid/density_kgpm3"], None),
        ("case-turbulence-model", mutate(cc, "/turbulence/model", "EBRSM"), ["/turbulence/model"], None),
        ("case-mesh-level", mutate(cc, "/mesh/level", "ultra"), ["/mesh/level"], None),
        ("case-wrong-type", mutate(cc, "/freerun", "cfd_mesh"), ["freerun"], None),
        ("case-huge-mesh", mutate(cc, "/mesh/path", "mesh-huge.json"), ["mesh-huge.json", "cells_normal", "estimated"], None),
    ]:
        f = write(g, stem + ".json", obj)
        case(f"{g}/{stem}", run(f), [stem + ".json"] + expect if stem != "case-huge-mesh" else expect, needs=needs, absent=[never])
    # the Reynolds-stress model with a wall treatment it does not have: from the turbulent plate case
    # of the key-table tests (its grid relative to this folder)
    pc = load("tests/core/data/keys/cfd-case-plot3d.json")
    pc["mesh"]["path"] = rel_ref(g, "tests/cfd/data/tmr-flatplate/flatplate_clust2_4levelsdown_35x25.p2dfmt")
    pc["output"]["directory"] = "never-written"
    pc["turbulence"]["model"] = "SSGLRR-omega"
    f = write(g, "case-rsm-wall-treatment.json", mutate(pc, "/turbulence/wall_treatment", "automatic"))
    case(f"{g}/case-rsm-wall-treatment", run(f), ["case-rsm-wall-treatment.json", "/turbulence/wall_treatment"], absent=[never])
    fr = load(f"{sph}/cfd-freerun.json")
    f_fr = lambda f: ["cfd", "simulate", f, "cases/spheroid/vehicle.json", f"{sph}/manoeuvre-thrust.json", "-o", "{out}"]
    for stem, obj, expect in [
        ("freerun-case-missing", mutate(fr, "/case", "no-such-case.json"), ["/case", "no-such-case.json"]),
        ("freerun-case-directory", mutate(fr, "/case", "."), ["/case", "a directory"]),
        ("freerun-wrong-type", mutate(fr, "/freerun", "cfd_case"), ["freerun"]),
    ]:
        f = write(g, stem + ".json", obj)
        case(f"{g}/{stem}", f_fr(f), [stem + ".json"] + expect)
    ca = load(f"{sph}/cfd-captive.json")
    for stem, obj, expect in [
        ("captive-case-missing", mutate(ca, "/case", "no-such-case.json"), ["/case", "no-such-case.json"]),
        ("captive-wrong-type", mutate(ca, "/freerun", "cfd_case"), ["freerun"]),
    ]:
        f = write(g, stem + ".json", obj)
        case(f"{g}/{stem}", ["check", f], [stem + ".json"] + expect)
    case(f"{g}/cfd-captive-engine", ["cfd", "captive", prog_src, "--engine", "wind", "--vehicle", "cases/spheroid/vehicle.json", "-o", "{out}"], ["--engine", "wind"])
    case(f"{g}/cfd-captive-vehicle-missing", ["cfd", "captive", prog_src, "--engine", "native", "--vehicle", "no-such-vehicle.json", "-o", "{out}"], ["--vehicle", "no-such-vehicle.json"])
    case(f"{g}/cfd-captive-settings-directory", ["cfd", "captive", prog_src, "--engine", "native", "--vehicle", "cases/spheroid/vehicle.json", "--settings", "cases", "-o", "{out}"], ["--settings", "a directory"])
    # cfd gci
    for stem, args, expect in [
        ("gci-nan", ["--h", "1", "2", "4", "--f", "nan", "1", "2"], ["--f", "nan"]),
        ("gci-zero-size", ["--h", "0", "2", "4", "--f", "1", "2", "3"], ["--h"]),
        ("gci-order", ["--h", "4", "2", "1", "--f", "1", "2", "3"], ["--h", "h1 < h2 < h3"]),
        ("gci-dim", ["--h", "100", "50", "25", "--cells", "--dim", "4", "--f", "1", "2", "3"], ["--dim"]),
        ("gci-two-values", ["--h", "1", "2", "--f", "1", "2", "3"], ["--h"]),
        ("gci-text", ["--h", "1", "2", "x", "--f", "1", "2", "3"], ["--h"]),
        ("gci-runs-missing", ["--runs", "no-a", "no-b", "no-c"], ["no-a", "metrics.json"]),
        ("gci-runs-and-h", ["--runs", "a", "b", "c", "--h", "1", "2", "3"], ["--runs"]),
    ]:
        case(f"{g}/{stem}", ["cfd", "gci", *args], expect)

    # ---- options of every command
    g = "options"
    for stem, args, expect in [
        ("no-command", [], ["subcommand"]),
        ("unknown-command", ["fly"], ["fly"]),
        ("simulate-unknown-option", ["simulate", remus_v, remus_turn, "--bogus", "-o", "{out}"], ["--bogus"]),
        ("simulate-integrator", ["simulate", remus_v, remus_turn, "--integrator", "magic", "-o", "{out}"], ["--integrator", "magic"]),
        ("simulate-rtol-text", ["simulate", remus_v, remus_turn, "--rtol", "tight", "-o", "{out}"], ["--rtol", "tight"]),
        ("simulate-rtol-negative", ["simulate", remus_v, remus_turn, "--rtol", "-1", "-o", "{out}"], ["--rtol"]),
        ("simulate-attitude", ["simulate", remus_v, remus_turn, "--attitude", "rodrigues", "-o", "{out}"], ["--attitude", "rodrigues"]),
        ("simulate-no-manoeuvre", ["simulate", remus_v, "-o", "{out}"], ["manoeuvres"]),
        ("simulate-vehicle-directory", ["simulate", "cases", remus_turn, "-o", "{out}"], ["vehicle", "cases", "a directory"]),
        ("simulate-manoeuvre-missing", ["simulate", remus_v, "no-such-manoeuvre.json", "-o", "{out}"], ["manoeuvres", "no-such-manoeuvre.json", "no such file"]),
        ("simulate-output-is-file", ["simulate", remus_v, remus_turn, "-o", "{tmp}/a-file"], ["a-file", "-o", "a file"]),
        ("simulate-output-under-file", ["simulate", remus_v, remus_turn, "-o", "{tmp}/a-file/run"], ["a-file", "-o", "is a file"]),
        ("montecarlo-samples", ["montecarlo", remus_v, remus_turn, "--samples", "-5", "-o", "{out}"], ["--samples"]),
        ("montecarlo-coverage", ["montecarlo", remus_v, remus_turn, "--coverage", "2", "-o", "{out}"], ["--coverage"]),
        ("montecarlo-no-std-errors", ["montecarlo", remus_v, remus_turn, "-o", "{out}"], ["coefficients-prestero.json", "std_error"]),
        ("montecarlo-no-output", ["montecarlo", remus_v, remus_turn], ["--output"]),
        ("refine-run-missing", ["refine", remus_v, "no-such-run", "--terms", "Nr", "-o", "{out}"], ["no-such-run", "trajectory.json"]),
        ("refine-run-unfinished", ["refine", remus_v, f"{REL}/records/unfinished-write", "--terms", "Nr", "-o", "{out}"], ["unfinished-write", "unfinished write"]),
        ("refine-output-directory", ["refine", remus_v, f"{REL}/records/good", "--terms", "Nr", "-o", "{tmp}"], ["-o", "a directory"]),
        ("refine-no-terms", ["refine", remus_v, f"{REL}/records/good", "-o", "{out}"], ["--terms"]),
        ("check-missing", ["check", "no-such-file.json"], ["no-such-file.json", "no such file"]),
        ("check-directory", ["check", "cases"], ["cases", "a directory"]),
        ("check-no-files", ["check"], ["files"]),
        ("check-untyped", ["check", f"{REL}/records/good/campaign.json"], ["campaign.json", "/freerun"]),
        ("terms-option", ["terms", "--html"], ["--html"]),
        ("pipeline-missing", ["pipeline", "no-such-pipeline.json"], ["case", "no-such-pipeline.json", "no such file"]),
        ("pipeline-directory", ["pipeline", "cases"], ["case", "cases", "a directory"]),
        ("cfd-run-missing", ["cfd", "run", "no-such-case.json"], ["no-such-case.json", "no such file"]),
        ("cfd-run-directory", ["cfd", "run", "cases"], ["cases", "a directory"]),
        ("cfd-no-subcommand", ["cfd"], ["subcommand"]),
        ("mesh-missing", ["mesh", "no-such-mesh.json", "--level", "medium", "-o", "{out}"], ["no-such-mesh.json", "no such file"]),
        ("mesh-no-level", ["mesh", f"{REL}/cfd/mesh-ok.json", "-o", "{out}"], ["--level"]),
        ("cfd-simulate-vehicle-missing", ["cfd", "simulate", f"{sph}/cfd-freerun.json", "no-such-vehicle.json", f"{sph}/manoeuvre-thrust.json", "-o", "{out}"], ["no-such-vehicle.json", "no such file"]),
        ("cfd-simulate-manoeuvre-directory", ["cfd", "simulate", f"{sph}/cfd-freerun.json", "cases/spheroid/vehicle.json", "cases", "-o", "{out}"], ["cases", "a directory"]),
    ]:
        case(f"{g}/{stem}", args, expect)

    # ---- propeller: blade tables and the open-water series (issue 25)
    g = "propeller"
    pr = load("cases/propellers/p4119.json")
    geo = lambda f: ["propeller", "geometry", f, "-o", "{out}"]
    generic(g, pr, "propeller", geo, "blades")
    for stem, path, value, expect in [
        ("radii-out-of-order", "/blade/3/r_over_R", 0.28, ["/blade/3/r_over_R", "0.28"]),
        ("radius-repeated", "/blade/6/r_over_R", 0.6, ["/blade/6/r_over_R", "0.6"]),
        ("chord-negative", "/blade/2/chord_over_D", -0.1, ["/blade/2/chord_over_D", "-0.1"]),
        ("chord-zero", "/blade/7/chord_over_D", 0.0, ["/blade/7/chord_over_D", "0"]),
        ("pitch-zero", "/blade/5/pitch_over_D", 0.0, ["/blade/5/pitch_over_D", "0"]),
        ("pitch-negative", "/blade/0/pitch_over_D", -1.105, ["/blade/0/pitch_over_D", "-1.105"]),
        ("section-unknown", "/blade/4/section", "naca4412", ["/blade/4/section", "naca4412"]),
        ("J-above-range", "/open_water/J/4", 1.3, ["/open_water/J", "entry 4", "1.3"]),
        ("J-below-range", "/open_water/J/0", 0.2, ["/open_water/J", "entry 0", "0.2"]),
        ("J-range-empty", "/open_water/J_max", 0.4, ["/open_water/J_max", "0.4"]),
        ("reynolds-zero", "/open_water/reynolds_07R", 0.0, ["/open_water/reynolds_07R", "0"]),
    ]:
        f = write(g, f"{stem}.json", mutate(pr, path, value))
        case(f"{g}/{stem}", geo(f), [f"{stem}.json"] + expect)

    with open(os.path.join(ROOT, "index.json"), "w") as fh:
        json.dump({"freerun": "bad_input_corpus",
                   "note": "written by make_corpus.py; each case: freerun ARGS must exit 2 with a message holding every "
                           "'expect' string, and write nothing ({out} and the 'absent' paths must not exist after)",
                   "cases": cases}, fh, indent=1)
        fh.write("\n")
    print(f"{len(cases)} cases, {sum(1 for c in cases if c.get('needs'))} of them need the strict reader")


if __name__ == "__main__":
    main(os.path.abspath(sys.argv[1]))
