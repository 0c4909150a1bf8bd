#!/usr/bin/env python3
"""The exports against the library (ctest export/onnx_in_opencv and export/c_header).

For every shipped model kind (observation x algorithm, and a .policy file), uavnav_export_trace
flies the checkpoint's deterministic policy in its env and records 1000 observations with the
library's actions; then

  onnx  `uavnav export --format onnx`: onnx.checker (full check, with shape inference), the graph
        (opset 13; Gemm with transB = 1, Relu, Tanh), the metadata, and cv2.dnn.readNetFromONNX
        run on all observations at once: every action within 1e-5 of the library's; the
        initializers evaluated in numpy (float64) too, which shows how far the library's own
        float32 actions are from the exact ones;
  c     `uavnav export --format c`: the header compiled with gcc -std=c99 -Wall -Wextra -Werror
        -pedantic into tests/export/c_driver.c (sums in double), its actions within 1e-5; the
        FLOAT_SUMS variant (float sums) within 2e-5 (FLOAT_SUMS_TOLERANCE); also included
        alone (unused), twice under two names in one file, and as C++.

Usage: check_export.py onnx|c UAVNAV_CLI TRACE_HELPER SOURCE_DIR WORK_DIR [GCC]
Exit code 77 (ctest SKIP_RETURN_CODE) when python3-onnx / python3-opencv (onnx) or gcc (c) is
missing; scripts/test installs them.
"""
import os
import shutil
import subprocess
import sys

TOLERANCE = 1e-5
COUNT = 1000

# checkpoint, scenario, env file (as configs/bench*.yaml fly them): one of each kind.
MODELS = [
    ("models/navigator_sac.ckpt", "missions_test.yaml", "navigator.yaml"),    # egocentric, SAC
    ("models/general_sac.ckpt", "generated_test.yaml", "general_rays.yaml"),  # rays, SAC
    ("models/hybrid_sac.ckpt", "paper_test.yaml", "hybrid_extended27.yaml"),  # extended27, SAC
    ("models/hybrid_td3.ckpt", "paper_test.yaml", "hybrid_extended27.yaml"),  # ... TD3
    ("models/paper_sac.ckpt", "paper_test.yaml", "paper_readings/repeat5_difference_sink.yaml"),
    ("models/paper_td3.ckpt", "paper_test.yaml", "paper_readings/repeat5_difference_sink.yaml"),
    ("models/paper_ddpg.ckpt", "paper_test.yaml", "paper_readings/repeat5_difference_sink.yaml"),
    ("models/seeds/navigator_robust_sac_seed2.policy", "missions_test.yaml", "navigator.yaml"),
]
# The header's <NAME>_FLOAT_SUMS variant sums in float, in another order than the library's
# float32: the two roundings add up. hybrid_td3's actor is the one where that passes 1e-5: its
# last layer sums |w h| up to 202 (the others: <= 83), and the library's own actions are up to
# 9.7e-6 from the same network evaluated in float64 (measured on these observations).
FLOAT_SUMS_TOLERANCE = 2 * TOLERANCE

def run(args, **kwargs):
    result = subprocess.run(args, capture_output=True, text=True, **kwargs)
    if result.returncode != 0:
        sys.exit("failed (%d): %s\n%s%s" % (result.returncode, " ".join(args), result.stdout,
                                            result.stderr))
    return result.stdout


def read_trace(path):
    with open(path) as f:
        obs_dim, act_dim, count = (int(x) for x in f.readline().split())
        rows = [[float(x) for x in line.split()] for line in f]
    assert len(rows) == count and all(len(r) == obs_dim + act_dim for r in rows), path
    return obs_dim, act_dim, rows


def check_onnx(cli, model_path, path, trace, report):
    import numpy as np
    import onnx
    import onnx.numpy_helper
    import cv2

    obs_dim, act_dim, rows = trace
    run([cli, "export", "--checkpoint", model_path, "--format", "onnx", "--out", path])
    model = onnx.load(path)
    onnx.checker.check_model(model, full_check=True)
    assert [(o.domain, o.version) for o in model.opset_import] == [("", 13)], model.opset_import
    ops = [n.op_type for n in model.graph.node]
    assert ops == ["Gemm", "Relu"] * (len(ops) // 2 - 1) + ["Gemm", "Tanh"], ops
    for node in model.graph.node:
        if node.op_type == "Gemm":
            assert [(a.name, a.i) for a in node.attribute] == [("transB", 1)], node
            assert len(node.input) == 3, node
    props = {p.key: p.value for p in model.metadata_props}
    assert props["uavnav.observation_dim"] == str(obs_dim), props
    assert props["uavnav.action_dim"] == str(act_dim), props
    assert props["uavnav.observation"].startswith(props["env.observation"] + " (%d floats" % obs_dim), props
    assert "velocity command v_x = " in props["uavnav.action"], props
    [inp], [out] = model.graph.input, model.graph.output
    assert (inp.name, out.name) == ("observation", "action")
    dims = [d.dim_param or d.dim_value for d in inp.type.tensor_type.shape.dim]
    assert dims == ["batch", obs_dim], dims

    data = np.array(rows, dtype=np.float32)
    observations, expected = data[:, :obs_dim], data[:, obs_dim:].astype(np.float64)
    net = cv2.dnn.readNetFromONNX(path)
    net.setInput(observations)
    opencv = net.forward().astype(np.float64)
    assert opencv.shape == expected.shape, opencv.shape
    opencv_diff = float(np.abs(opencv - expected).max())

    # The same graph in numpy (float64) from the file's initializers.
    weights = {t.name: onnx.numpy_helper.to_array(t).astype(np.float64) for t in model.graph.initializer}
    x = observations.astype(np.float64)
    layers = len(weights) // 2
    for l in range(layers):
        x = x @ weights["layer%d.weight" % l].T + weights["layer%d.bias" % l]
        x = np.maximum(x, 0) if l + 1 < layers else np.tanh(x)
    numpy_diff = float(np.abs(x - expected).max())
    report.append((model_path, props["env.observation"], props["uavnav.algorithm"], len(rows),
                   "opencv %.2g, numpy %.2g" % (opencv_diff, numpy_diff)))
    assert np.isfinite(opencv).all(), model_path
    assert opencv_diff <= TOLERANCE, (model_path, opencv_diff, TOLERANCE)
    assert numpy_diff <= TOLERANCE, (model_path, numpy_diff, TOLERANCE)


def check_c(cli, gcc, source_dir, model_path, work, trace_path, trace, report):
    obs_dim, act_dim, rows = trace
    header = os.path.join(work, "exported_policy.h")
    run([cli, "export", "--checkpoint", model_path, "--format", "c", "--name", "exported_policy",
         "--out", header])
    flags = ["-std=c99", "-Wall", "-Wextra", "-Werror", "-pedantic", "-O2"]

    def max_diff(defines):
        program = os.path.join(work, "c_driver")
        run([gcc] + flags + defines + ['-DPOLICY_HEADER="%s"' % header,
                                       os.path.join(source_dir, "tests", "export", "c_driver.c"),
                                       "-o", program, "-lm"])
        with open(trace_path) as f:
            out = run([program], stdin=f).split()
        assert out[0] == "observations" and int(out[1]) == len(rows), out
        return float(out[3])
    diff = max_diff([])
    float_diff = max_diff(["-DEXPORTED_POLICY_FLOAT_SUMS"])
    with open(header) as f:
        text = f.read()

    def field(key):
        return text.split(" *   %s = " % key, 1)[1].split("\n", 1)[0]
    report.append((model_path, field("env.observation"), field("uavnav.algorithm"), len(rows),
                   "c %.2g, c float sums %.2g" % (diff, float_diff)))
    assert diff <= TOLERANCE, (model_path, diff, TOLERANCE)
    assert float_diff <= FLOAT_SUMS_TOLERANCE, (model_path, float_diff, FLOAT_SUMS_TOLERANCE)
    # Included and not called: no unused-variable or unused-function warning either.
    unused = os.path.join(work, "unused.c")
    with open(unused, "w") as f:
        f.write('#include "exported_policy.h"\nint main(void) { return EXPORTED_POLICY_ACTION_DIM - %d; }\n'
                % act_dim)
    run([gcc] + flags + ["-c", unused, "-o", unused + ".o"], cwd=work)


def main():
    mode, cli, trace_helper, source_dir, work = sys.argv[1:6]
    gcc = sys.argv[6] if len(sys.argv) > 6 else shutil.which("gcc")
    if mode == "onnx":
        try:
            import cv2  # noqa: F401
            import numpy  # noqa: F401
            import onnx  # noqa: F401
        except ImportError as e:
            print("SKIP: %s (Debian: python3-onnx python3-opencv; scripts/test installs them)" % e)
            return 77
    elif mode == "c":
        if not gcc or not shutil.which(gcc):
            print("SKIP: no gcc")
            return 77
    else:
        sys.exit("mode must be onnx or c, got %r" % mode)
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    report = []
    for checkpoint, scenario, env in MODELS:
        model_path = os.path.join(source_dir, checkpoint)
        name = os.path.splitext(os.path.basename(checkpoint))[0]
        model_work = os.path.join(work, name)
        os.makedirs(model_work)
        trace_path = os.path.join(model_work, "trace.txt")
        flown = run([trace_helper, model_path, os.path.join(source_dir, "configs", "scenarios", scenario),
                     os.path.join(source_dir, "configs", "env", env), str(COUNT), trace_path])
        print("%s: %s" % (checkpoint, flown.strip()))
        trace = read_trace(trace_path)
        if mode == "onnx":
            check_onnx(cli, model_path, os.path.join(model_work, name + ".onnx"), trace, report)
        else:
            check_c(cli, gcc, source_dir, model_path, model_work, trace_path, trace, report)
    if mode == "c":
        # Two policies in one file (their own prefixes), and the header from C++.
        both = os.path.join(work, "both.c")
        for name, checkpoint in (("nav_a", MODELS[0][0]), ("gen_b", MODELS[1][0])):
            run([cli, "export", "--checkpoint", os.path.join(source_dir, checkpoint), "--format", "c",
                 "--name", name, "--out", os.path.join(work, name + ".h")])
        with open(both, "w") as f:
            f.write('#include "nav_a.h"\n#include "gen_b.h"\n'
                    "void fly(const float* o, float* a, const float* p, float* b) {\n"
                    "  nav_a_act(o, a);\n  gen_b_act(p, b);\n}\n")
        run([gcc, "-std=c99", "-Wall", "-Wextra", "-Werror", "-pedantic", "-c", both, "-o", both + ".o"],
            cwd=work)
        gxx = shutil.which("g++")
        if gxx:
            run([gxx, "-std=c++17", "-Wall", "-Wextra", "-Werror", "-pedantic", "-x", "c++", "-c", both,
                 "-o", both + ".cpp.o"], cwd=work)
    for row in report:
        print("%-48s %-11s %-5s %5d  max |diff| %s" % ((os.path.relpath(row[0], source_dir),) + row[1:]))
    return 0


if __name__ == "__main__":
    sys.exit(main())
