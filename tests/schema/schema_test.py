"""The JSON Schemas `vesph schema scene|study` prints, checked with an independent
validator (python3-jsonschema, draft 2020-12): every committed scene and study file
validates; each bad document below is refused by the schema and by `vesph validate`
alike, so an editor flags what vesph would refuse.

Usage: /usr/bin/python3 tests/schema/schema_test.py VESPH REPOSITORY_ROOT
"""
import copy
import json
import os
import subprocess
import sys
import tempfile

try:
    import jsonschema
except ImportError:
    sys.exit("schema_test: needs Debian's python3-jsonschema under /usr/bin/python3 (scripts/install-deps.sh)")

vesph, root = sys.argv[1], sys.argv[2]


def schema(kind):
    out = subprocess.run([vesph, "schema", kind], check=True, capture_output=True, text=True).stdout
    s = json.loads(out)
    jsonschema.Draft202012Validator.check_schema(s)
    return jsonschema.Draft202012Validator(s)


validators = {"scene": schema("scene"), "study": schema("study")}
failures = []


def errors(kind, document):
    return sorted(validators[kind].iter_errors(document), key=lambda e: list(e.path))


# Every committed file validates against its schema.
files = []
for d, _, names in os.walk(os.path.join(root, "studies")):
    files += [os.path.join(d, n) for n in names if n.endswith(".json")]
files.append(os.path.join(root, "tests", "studies", "data", "tiny_exact_convergence.json"))
for f in sorted(files):
    doc = json.load(open(f))
    kind = "study" if "study" in doc and "scene" in doc else "scene"
    for e in errors(kind, doc):
        failures.append("%s (%s): %s at %s" % (os.path.relpath(f, root), kind, e.message, "/".join(map(str, e.path))))

scene = {
    "box": [0.8, 0.8, 2.0], "dx": 0.1,
    "fluid": {"density": 1, "solvent_viscosity": 1, "sound_speed": 20, "polymer": {"viscosity": 1, "deborah": 0.5}},
    "shear_rate": 1, "run": {"strain": 1, "sample_every_strain": 0.1},
}


def changed(path, value=None, delete=False):
    d = copy.deepcopy(scene)
    node = d
    for k in path[:-1]:
        node = node[k]
    if delete:
        del node[path[-1]]
    else:
        node[path[-1]] = value
    return d


bad_scenes = [
    ("unknown key", changed(["fluid", "viscosity"], 1)),
    ("misspelt top-level key", changed(["shear_rte"], 1)),
    ("missing required key", changed(["dx"], delete=True)),
    ("wrong type", changed(["dx"], "0.1")),
    ("non-positive scale", changed(["fluid", "sound_speed"], 0)),
    ("beyond the magnitude limit", changed(["fluid", "density"], 1e300)),
    ("not a choice", changed(["numerics"], {"conformation": "cholesky"})),
    ("above its bound", changed(["numerics"], {"time_step_safety": 2})),
    ("box of two numbers", changed(["box"], [1, 2])),
    ("strain and time", changed(["run"], {"strain": 1, "time": 1})),
    ("neither strain nor time", changed(["run"], {"sample_every_strain": 0.1})),
    ("lambda and De", changed(["fluid", "polymer"], {"viscosity": 1, "deborah": 1, "relaxation_time": 1})),
    ("count and volume fraction", changed(["spheres"], {"radius": 0.25, "count": 1, "volume_fraction": 0.1})),
    ("volume fraction above close packing", changed(["spheres"], {"radius": 0.25, "volume_fraction": 0.7})),
    ("negative count", changed(["spheres"], {"radius": 0.25, "count": -1})),
    ("non-integer seed", changed(["spheres"], {"radius": 0.25, "count": 1, "seed": 1.5})),
]
study = {"study": "schema_test", "scene": scene, "sweep": {"fluid.sound_speed": [20, 30]}}
bad_studies = [
    ("unknown study key", dict(study, sweeps={"dx": [0.1]})),
    ("missing name", {k: v for k, v in study.items() if k != "study"}),
    ("empty sweep object", dict(study, sweep={})),
    ("sweep value not a list", dict(study, sweep={"dx": 0.1})),
    ("unknown kind", dict(study, kind="grid")),
    ("ensemble without members", dict(study, ensemble={"seed": 1})),
    ("unknown key in the base scene", dict(study, scene=changed(["fluid", "viscosity"], 1))),
    ("two run lengths in the base scene", dict(study, scene=changed(["run"], {"strain": 1, "time": 1}))),
    ("convergence with one value", dict(study, kind="convergence", sweep={"fluid.sound_speed": [20, 30]},
                                        convergence={"vary": {"dx": [0.1]}, "reference": "exact",
                                                     "quantities": ["relative_viscosity"]})),
]

with tempfile.TemporaryDirectory() as tmp:
    def vesph_refuses(document):
        path = os.path.join(tmp, "doc.json")
        json.dump(document, open(path, "w"))
        r = subprocess.run([vesph, "validate", path], capture_output=True, text=True)
        return r.returncode == 2, (r.stderr.strip().splitlines() or [""])[0]

    for kind, doc in [("scene", scene), ("study", study)]:
        if errors(kind, doc):
            failures.append("the good %s fails its schema: %s" % (kind, errors(kind, doc)[0].message))
        refused, message = vesph_refuses(doc)
        if refused:
            failures.append("vesph refuses the good %s: %s" % (kind, message))
    for kind, cases in [("scene", bad_scenes), ("study", bad_studies)]:
        for name, doc in cases:
            if not errors(kind, doc):
                failures.append("%s '%s': the schema accepts it" % (kind, name))
            refused, message = vesph_refuses(doc)
            if not refused:
                failures.append("%s '%s': vesph validate accepts it (%s)" % (kind, name, message))
    print("%d committed files, %d bad scenes, %d bad studies checked" % (len(files), len(bad_scenes), len(bad_studies)))

for f in failures:
    print("FAIL", f)
sys.exit(1 if failures else 0)
