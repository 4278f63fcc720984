"""Hostile input files for tests/hostile/cases.txt, made from one synthetic trial (t0/) and its
analysis (r/): zero-byte, truncated, wrong-type, NaN/inf/huge, CSV dialects and wrong columns,
foreign and broken databases. Run in the scratch folder of tests/hostile/run_cases.sh."""
import json
import os
import sqlite3
import sys

src = sys.argv[1]
os.makedirs("f", exist_ok=True)


def write(name, data):
    with open(name, "wb" if isinstance(data, bytes) else "w") as f:
        f.write(data)


def text(name):
    return open(name, encoding="utf-8").read()


def variant(base, name, edit):
    doc = json.load(open(base))
    edit(doc)
    write(name, json.dumps(doc))


def setpath(doc, path, value):
    for key in path[:-1]:
        doc = doc[key]
    doc[path[-1]] = value


# Generic broken files.
write("f/zero", b"")
write("f/junk.bin", bytes(range(256)) * 8)
write("f/utf16.json", '{"fps": 240}'.encode("utf-16"))
write("f/deep.json", "[" * 100000 + "]" * 100000)
write("f/array.json", "[1, 2, 3]")
write("f/syntax.json", '{"fps": 240,,}')
write("f/overflow.json", '{"fps": 1e400}')
os.makedirs("f/a_folder.json", exist_ok=True)
write("f/text.mp4", "this is not a video\n")
write("f/zero.mp4", b"")
write("f/truncated.mp4", open("t0/video.mp4", "rb").read()[:5000])
write("f/zero.png", b"")
write("f/truncated.png", open("t0/calib.png", "rb").read()[:3000])
write("f/text.png", "not an image\n")

# trial.json variants, beside the trial's files (its relative paths resolve there).
trial = "t0/trial.json"
write("t0/h_zero.json", b"")
write("t0/h_truncated.json", text(trial)[: len(text(trial)) // 2])
write("t0/h_bom_syntax.json", "\ufeff" + text(trial).replace('"fps"', '"fps",', 1))
trial_edits = {
    "fps_string": (["fps"], "fast"), "fps_negative": (["fps"], -240), "fps_zero": (["fps"], 0),
    "fps_huge": (["fps"], 1e300), "hill_number": (["hill"], 5), "name_number": (["athlete", "name"], 5),
    "mass_string": (["athlete", "body_mass"], "sixty"), "mass_negative": (["athlete", "body_mass"], -5),
    "height_huge": (["athlete", "height"], 1e308), "equipment_number": (["athlete", "equipment"], 5),
    "equipment_mass": (["athlete", "equipment", 0, "mass"], "x"), "protocol_number": (["force", "protocol"], 7),
    "columns_number": (["force", "columns"], {"Fa": 5}), "calibration_list": (["calibration"], [1, 2]),
    "frame_size_zero": (["calibration", "frame_size"], 0), "video_missing": (["video"], "no_such.mp4"),
    "video_folder": (["video"], "truth"), "video_zero": (["video"], "../f/zero.mp4"),
    "video_truncated": (["video"], "../f/truncated.mp4"), "video_text": (["video"], "../f/text.mp4"),
    "force_missing": (["force", "file"], "no_such.csv"), "force_zero": (["force", "file"], "../f/zero"),
    "calib_image_missing": (["calibration", "image"], "no_such.png"),
    "calib_image_truncated": (["calibration", "image"], "../f/truncated.png"),
}
for name, (path, value) in trial_edits.items():
    variant(trial, f"t0/h_{name}.json", lambda d, p=path, v=value: setpath(d, p, v))
write("t0/h_overflow.json", text(trial).replace('"fps": 240.0', '"fps": 1e400'))

# Force recordings (t,Fa,pc12,pc10,pc6,pc0 at 2000 Hz).
force = text("t0/force.csv").splitlines()
header, rows = force[0], force[1:]


def force_csv(name, lines):
    write(f"f/{name}.csv", "\n".join(lines) + "\n")


def with_cell(row_index, column, value):
    out = list(rows)
    cells = out[row_index].split(",")
    cells[column] = value
    out[row_index] = ",".join(cells)
    return [header] + out


force_csv("force_header_only", [header])
write("f/force_truncated.csv", "\n".join(force)[: len("\n".join(force)) // 2 - 7])
force_csv("force_text_cell", with_cell(200, 1, "abc"))
force_csv("force_nan_cell", with_cell(200, 1, "nan"))
force_csv("force_inf_cell", with_cell(200, 1, "inf"))
force_csv("force_huge_cell", with_cell(200, 1, "1e308"))
force_csv("force_overflow_cell", with_cell(200, 1, "1e400"))
force_csv("force_no_fa", [header.replace("Fa", "Fx")] + rows)
force_csv("force_one_column", [r.split(",")[0] for r in force])
force_csv("force_ragged", [header] + rows[:100] + [",".join(rows[100].split(",")[:3])] + rows[101:])
force_csv("force_duplicate_column", [header.replace("pc10", "pc12")] + rows)
force_csv("force_backwards_t", [header] + rows[:300] + [rows[100]] + rows[300:])
force_csv("force_gap", [header] + rows[:300] + rows[400:])
force_csv("force_few_rows", [header] + rows[:5])
write("f/force_semicolon_comma.csv", "\n".join(l.replace(",", ";").replace(".", ",") for l in force) + "\n")
write("f/force_crlf.csv", "\r\n".join(force) + "\r\n")
write("f/force_bom.csv", "\ufeff" + "\n".join(force) + "\n")
force_csv("force_long_line", [header] + rows[:10] + ["1" * 100000] + rows[10:])

# Landmark files (r/landmarks.csv: frame,<name>_u,_v,_q,_x,_y).
marks = text("r/landmarks.csv").splitlines()
mhead, mrows = marks[0], marks[1:]
full = next(i for i, r in enumerate(mrows) if "" not in r.split(",")[1:])


def marks_csv(name, lines):
    write(f"f/{name}.csv", "\n".join(lines) + "\n")


def mark_cell(column, value, row=None):
    out = list(mrows)
    i = full if row is None else row
    cells = out[i].split(",")
    cells[column] = value
    out[i] = ",".join(cells)
    return [mhead] + out


marks_csv("marks_header_only", [mhead])
write("f/marks_truncated.csv", "\n".join(marks)[: len("\n".join(marks)) * 2 // 3 - 3])
marks_csv("marks_text_cell", mark_cell(1, "abc"))
marks_csv("marks_inf_cell", mark_cell(1, "inf"))
marks_csv("marks_overflow_cell", mark_cell(1, "1e400"))
marks_csv("marks_huge_cell", mark_cell(1, "1e300"))
marks_csv("marks_frame_fraction", mark_cell(0, "12.5"))
marks_csv("marks_frame_huge", mark_cell(0, "3000000000"))
marks_csv("marks_frame_negative_huge", mark_cell(0, "-3000000000"))
marks_csv("marks_frame_duplicate", [mhead] + mrows[:20] + [mrows[19]] + mrows[20:])
marks_csv("marks_frame_backwards", [mhead] + mrows[:20] + [mrows[5]] + mrows[21:])
marks_csv("marks_no_frame", [mhead.replace("frame", "f", 1)] + mrows)
marks_csv("marks_no_hip", [mhead.replace("hip_", "hop_")] + mrows)
marks_csv("marks_ragged", [mhead] + mrows[:30] + [",".join(mrows[30].split(",")[:4])] + mrows[31:])
write("f/marks_semicolon.csv", "\n".join(l.replace(",", ";") for l in marks) + "\n")
write("f/marks_bom.csv", "\ufeff" + "\n".join(marks) + "\n")

# calib.json variants.
calib = "r/calib.json"
write("f/calib_truncated.json", text(calib)[: len(text(calib)) // 2])
variant(calib, "f/calib_abc.json", lambda d: d["homography_world_to_pixel"][0].__setitem__(0, "abc"))
variant(calib, "f/calib_shape.json", lambda d: d.__setitem__("homography_world_to_pixel", [[1, 2], [3, 4]]))
variant(calib, "f/calib_singular.json", lambda d: d.__setitem__("homography_world_to_pixel", [[0] * 3] * 3))
variant(calib, "f/calib_huge.json", lambda d: d["homography_world_to_pixel"][0].__setitem__(0, 1e308))
variant(calib, "f/calib_no_h.json", lambda d: d.pop("homography_world_to_pixel"))
write("f/calib_overflow.json", text(calib).replace('"homography_world_to_pixel": [', '"homography_world_to_pixel": [1e400, ', 1))

# Athlete files.
athlete = json.load(open(trial))["athlete"]
write("f/athlete.json", json.dumps(athlete))
write("f/athlete_truncated.json", json.dumps(athlete)[:200])
for name, (key, value) in {"height_string": ("height", "tall"), "height_negative": ("height", -1.75),
                           "height_overflow": ("height", None), "mass_zero": ("body_mass", 0),
                           "equipment_object": ("equipment", {"a": 1}), "no_mass": ("body_mass", "DEL"),
                           "total_below": ("total_mass", 10)}.items():
    doc = dict(athlete)
    if value == "DEL":
        doc.pop(key)
    else:
        doc[key] = value
    write(f"f/athlete_{name}.json", json.dumps(doc).replace("null", "1e400"))
doc = json.loads(json.dumps(athlete))
doc["equipment"][0]["segment"] = "wings"
write("f/athlete_segment.json", json.dumps(doc))
doc = json.loads(json.dumps(athlete))
del doc["equipment"][1]["mass"]
write("f/athlete_item_mass.json", json.dumps(doc))

# Control points (u,v,x,y) and lines.
points = text(f"{src}/tests/data/calib/points_world.csv").splitlines()
write("f/points_header_only.csv", points[0] + "\n")
write("f/points_text.csv", "\n".join([points[0], "abc," + points[1].split(",", 1)[1]] + points[2:]) + "\n")
write("f/points_inf.csv", "\n".join([points[0], "inf," + points[1].split(",", 1)[1]] + points[2:]) + "\n")
write("f/points_duplicate.csv", "\n".join([points[0]] + [points[1]] * 6) + "\n")
write("f/points_no_x.csv", "\n".join([points[0].replace("x", "q", 1)] + points[1:]) + "\n")
write("f/lines_text.csv", "label,u,v\nedge,abc,1\nedge,2,3\n")
write("f/lines_one_point.csv", "label,u,v\nedge,10,10\n")

# DeepLabCut and per-point files.
dlc = "scorer,DLC,DLC,DLC\nbodyparts,hipR,hipR,hipR\ncoords,x,y,likelihood\n"
write("f/dlc_ok.csv", dlc + "5,1,2,0.9\n6,1.5,2.5,0.8\n")
write("f/dlc_frame_huge.csv", dlc + "3000000000,1,2,0.9\n")
write("f/dlc_text.csv", dlc + "5,abc,2,0.9\n")
write("f/dlc_inf.csv", dlc + "5,inf,2,0.9\n")
write("f/dlc_likelihood.csv", dlc + "5,1,2,7\n")
write("f/dlc_two_rows.csv", "scorer,DLC,DLC,DLC\nbodyparts,hipR,hipR,hipR\n")
write("f/dlc_no_coords.csv", "scorer,DLC,DLC,DLC\nbodyparts,hipR,hipR,hipR\nfoo,x,y,likelihood\n5,1,2,0.9\n")
write("f/dlc_ragged.csv", dlc + "5,1\n")
write("f/point_text.csv", "frame,x,y\n1,abc,2\n")
write("f/point_frame.csv", "frame,x,y\nx,1,2\n")
write("f/point_no_y.csv", "frame,x,z\n1,1,2\n")

# Aerodynamics: a wind-tunnel table, coefficient folders, postures.
tunnel = text(f"{src}/tests/data/flight/wind_tunnel_synthetic.csv").splitlines()
write("f/tunnel_header_only.csv", tunnel[0] + "\n")
write("f/tunnel_text.csv", "\n".join([tunnel[0], "abc," + tunnel[1].split(",", 1)[1]] + tunnel[2:]) + "\n")
write("f/tunnel_inf.csv", "\n".join([tunnel[0], "inf," + tunnel[1].split(",", 1)[1]] + tunnel[2:]) + "\n")
write("f/tunnel_no_sl.csv", "\n".join([tunnel[0].replace("S_L", "S_X")] + tunnel[1:]) + "\n")
write("f/tunnel_few.csv", "\n".join(tunnel[:4]) + "\n")
for name, content in {"zero": "", "text": "a,b\nx,y\n"}.items():
    os.makedirs(f"f/coef_{name}", exist_ok=True)
    for part in ("SL", "SD", "QM"):
        write(f"f/coef_{name}/{part}_coefficients.csv", content)
write("f/postures_text.csv", "alpha,theta,sigma,lambda,phi\nabc,70,60,10,170\n")
write("f/postures_nan.csv", "alpha,theta,sigma,lambda,phi\nnan,70,60,10,170\n")
write("f/postures_no_phi.csv", "alpha,theta,sigma,lambda\n30,70,60,10\n")
write("f/areas_text.csv", "t,S_L,S_D\n0,abc,0.5\n0.1,0.4,0.5\n")
write("f/areas_backwards.csv", "t,S_L,S_D\n0.2,0.4,0.5\n0.1,0.4,0.5\n")
write("f/areas_inf.csv", "t,S_L,S_D\n0,inf,0.5\n0.1,0.4,0.5\n")
write("f/posture_text.csv", "t,alpha,theta,sigma\n0,abc,70,60\n")
write("f/hill_text.json", '{"name": 5, "profile": "abc"}')

# Study databases: ours (one trial), another program's, not SQLite, truncated, a result variant.
write("f/not_a_db.db", "SQLite format 2\nthis is text\n")
foreign = sqlite3.connect("f/foreign.db")
foreign.execute("create table trials(x)")
foreign.commit()
foreign.close()
results = json.load(open("r/results.json"))
for name, edit in {"id_number": lambda r: r["trial"].__setitem__("id", 5),
                   "mass_negative": lambda r: r["trial"]["athlete"].__setitem__("body_mass", -5),
                   "no_trial": lambda r: r.pop("trial")}.items():
    doc = json.loads(json.dumps(results))
    edit(doc)
    write(f"f/results_{name}.json", json.dumps(doc))
write("f/results_truncated.json", json.dumps(results)[:500])
write("f/trials_header_only.csv", "id,athlete,round,distance\n")
write("f/trials_distance_text.csv", "id,athlete,round,distance\nA1,a,1,far\n")
write("f/trials_distance_nan.csv", "id,athlete,round,distance\nA1,a,1,nan\n")
write("f/trials_mass_negative.csv", "id,athlete,round,distance,body_mass\nA1,a,1,100,-60\n")
write("f/trials_no_id.csv", "who,round,distance\na,1,100\n")
