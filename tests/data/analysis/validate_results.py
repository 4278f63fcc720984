#!/usr/bin/python3
"""Validates results.json files against data/schema/results.schema.json (Debian's
python3-jsonschema, draft 2020-12), and checks that the schema is strict: mutated copies of the
first file (a missing take-off posture key, wrong types, a null part without its reason) must fail.

Usage: validate_results.py SCHEMA RESULTS_JSON [RESULTS_JSON...] [--mutations]
"""
import copy
import json
import sys

import jsonschema


def errors_of(validator, document):
    return sorted(validator.iter_errors(document), key=lambda e: list(e.absolute_path))


def mutations(doc):
    """(name, mutated copy) pairs that a strict schema must refuse."""
    out = []
    def mutate(name, change):
        d = copy.deepcopy(doc)
        change(d)
        out.append((name, d))
    if isinstance(doc.get("takeoff_posture"), dict):
        for key in ["tau", "kappa", "hip", "knee", "epsilon", "Vx", "t"]:
            mutate(f"take-off posture without '{key}'", lambda d, k=key: d["takeoff_posture"].pop(k))
        mutate("take-off posture 'tau' as a string", lambda d: d["takeoff_posture"].__setitem__("tau", str(d["takeoff_posture"]["tau"])))
        mutate("take-off posture 'hip' null", lambda d: d["takeoff_posture"].__setitem__("hip", None))
        mutate("take-off posture a list", lambda d: d.__setitem__("takeoff_posture", [1, 2]))
    mutate("take-off posture null without a reason",
           lambda d: (d.__setitem__("takeoff_posture", None), d.pop("takeoff_posture_error", None)))
    mutate("'frames' as a string", lambda d: d.__setitem__("frames", str(d["frames"])))
    mutate("'fps' negative", lambda d: d.__setitem__("fps", -240))
    mutate("no software_version", lambda d: d.pop("software_version"))
    mutate("video checksum too short", lambda d: d["inputs"]["video"].__setitem__("sha256", "abc"))
    mutate("unknown landmark source", lambda d: d.__setitem__("landmark_source", "guessed"))
    mutate("no kinematics part", lambda d: d.pop("kinematics"))
    mutate("no quality section", lambda d: d.pop("quality"))
    mutate("quality item with an unknown code",
           lambda d: d["quality"].append({"code": "looks_odd", "stage": "tracking", "severity": "warning", "message": "x"}))
    mutate("quality item without a message",
           lambda d: d["quality"].append({"code": "tracking_lost", "stage": "tracking", "severity": "warning"}))
    mutate("kinematics filter mode unknown", lambda d: d["kinematics"]["filter"].__setitem__("mode", "magic"))
    mutate("kinematics split frame as a string",
           lambda d: d["kinematics"]["filter"].__setitem__("split_at_takeoff_frame", "124"))
    mutate("by_distance row without 'distance'", lambda d: d["by_distance"][0].pop("distance") if d["by_distance"] else d.__setitem__("by_distance", {}))
    if isinstance(doc.get("force"), dict):
        mutate("force without 'F2_F1'", lambda d: d["force"].pop("F2_F1"))
        mutate("force 'Vmax' as a string", lambda d: d["force"].__setitem__("Vmax", "fast"))
        mutate("force present but video_only true", lambda d: d.__setitem__("video_only", True))
    else:
        mutate("force null without a reason", lambda d: d.pop("force_error"))
    if isinstance(doc.get("sync"), dict):
        mutate("sync 'flagged' as a number", lambda d: d["sync"].__setitem__("flagged", 0))
        mutate("sync without trigger_photocell", lambda d: d["sync"].pop("trigger_photocell"))
    else:
        mutate("sync null without a reason", lambda d: d.pop("sync_error"))
    return out


def main(argv):
    args = [a for a in argv[1:] if not a.startswith("--")]
    check_mutations = "--mutations" in argv
    schema = json.load(open(args[0]))
    jsonschema.Draft202012Validator.check_schema(schema)
    validator = jsonschema.Draft202012Validator(schema)
    failed = 0
    for path in args[1:]:
        errors = errors_of(validator, json.load(open(path)))
        for e in errors[:10]:
            print(f"{path}: {'/'.join(map(str, e.absolute_path)) or '(top)'}: {e.message[:200]}")
        print(f"{path}: {'valid' if not errors else 'INVALID'} against {args[0]}")
        failed += bool(errors)
    if check_mutations:
        doc = json.load(open(args[1]))
        refused = 0
        cases = mutations(doc)
        for name, mutated in cases:
            if errors_of(validator, mutated):
                refused += 1
            else:
                print(f"schema too loose: accepted a copy with {name}")
                failed += 1
        print(f"schema refused {refused}/{len(cases)} mutated copies of {args[1]}")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
