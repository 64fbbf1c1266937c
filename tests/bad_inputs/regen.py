"""Regenerate expected.json from the current CLI (python tests/bad_inputs/regen.py)."""
import json, subprocess, sys, os, shutil, tempfile
D = "tests/bad_inputs"  # run from the repo root; review every message before committing
cases = {
 "gen_rects_point_n_1e308": ["gen", "rects-point", "--n", "1e308", "-o", "{tmp}/s.json"],
 "gen_staircase_step_1e308": ["gen", "staircase", "--n", "64", "--param", "step=1e308", "-o", "{tmp}/s.json"],
 "gen_bricks_brick_h_1e-300": ["gen", "bricks", "--n", "64", "--param", "brick_h=1e-300", "-o", "{tmp}/s.json"],
 "gen_long_thin_count_1e9": ["gen", "long-thin", "--n", "64", "--param", "count=1e9", "-o", "{tmp}/s.json"],
 "gen_seed_negative": ["gen", "rects-point", "--n", "64", "--seed", "-1", "-o", "{tmp}/s.json"],
 "import_huge_header": ["import", "movingai", "{dir}/huge_header.map", "-o", "{tmp}/mv"],
 "import_not_utf8": ["import", "movingai", "{dir}/not_utf8.map", "-o", "{tmp}/mv"],
 "import_query_negative": ["import", "movingai", "{dir}/ok.map", "--query", "-1", "-o", "{tmp}/mv"],
 "run_scene_1e308": ["run", "{dir}/scene_1e308.json", "--strategy", "bug2"],
 "validate_scene_1e308": ["validate", "{dir}/scene_1e308.json"],
 "run_max_motions_2_64": ["run", "{dir}/ok_scene.json", "--strategy", "bug2", "--max-motions", "18446744073709551616"],
 "export_garbage_db": ["export", "{dir}/garbage.sqlite", "--csv", "{tmp}/o.csv"],
 "export_foreign_db": ["export", "{dir}/foreign.sqlite", "--csv", "{tmp}/o.csv"],
 "export_directory": ["export", "{dir}", "--csv", "{tmp}/o.csv"],
 "report_garbage_db": ["report", "{dir}/garbage.sqlite", "-o", "{tmp}/r.html"],
 "bench_db_directory": ["bench", "--default", "--db", "{dir}"],
 "bench_db_garbage": ["bench", "--default", "--db", "{tmpcopy:garbage.sqlite}"],
 "bench_db_foreign": ["bench", "--default", "--db", "{tmpcopy:foreign.sqlite}"],
 "plot_run_trace_dict": ["plot", "{dir}/ok_scene.json", "{dir}/run_trace_dict.json", "-o", "{tmp}/p.svg"],
 "plot_run_reached_string": ["plot", "{dir}/ok_scene.json", "{dir}/run_reached_string.json", "-o", "{tmp}/p.svg"],
 "plot_run_trace_inf": ["plot", "{dir}/ok_scene.json", "{dir}/run_trace_inf.json", "-o", "{tmp}/p.svg"],
 "bench_deep_toml": ["bench", "{dir}/deep.toml", "--db", "{tmp}/d.sqlite"],
 "growth_n_to_inf": ["experiment", "growth", "--strategy", "bug2", "--family", "rects-point", "--n", "16..inf"],
 "growth_per_octave_huge": ["experiment", "growth", "--strategy", "bug2", "--family", "rects-point", "--n", "16..64", "--per-octave", "10000000"],
 "growth_seeds_0": ["experiment", "growth", "--strategy", "bug2", "--family", "rects-point", "--n", "16..64", "--seeds", "0"],
 "plot_run_reveals_bad": ["plot", "{dir}/ok_scene.json", "{dir}/run_reveals_bad.json", "-o", "{tmp}/p.svg"],
}
out = {}
for name, argv in cases.items():
    tmp = tempfile.mkdtemp()
    a = []
    for x in argv:
        if x.startswith("{tmpcopy:"):
            f = x[len("{tmpcopy:"):-1]; shutil.copy(os.path.join(D, f), os.path.join(tmp, f)); x = os.path.join(tmp, f)
        a.append(x.replace("{dir}", D).replace("{tmp}", tmp))
    p = subprocess.run([sys.executable, "-m", "mapless", *a], capture_output=True, text=True, timeout=120)
    err = p.stderr.replace(D, "{dir}").replace(tmp, "{tmp}").strip()
    print(name, p.returncode, repr(err[:300]))
    out[name] = {"argv": argv, "stderr": err}
json.dump(out, open(os.path.join(D, "expected.json"), "w"), indent=1)
