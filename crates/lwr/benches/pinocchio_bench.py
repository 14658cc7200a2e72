#!/usr/bin/env python3
"""Times Pinocchio's C++ algorithms on the LWR4+ URDF, for comparison with `cargo bench -p lwr`.

Setup (once):  python3 -m venv /tmp/pinvenv && /tmp/pinvenv/bin/pip install pin numpy
Run:           /tmp/pinvenv/bin/python crates/lwr/benches/pinocchio_bench.py

Method: each algorithm is called N times in a tight Python loop on seeded random inputs (same
ranges as the fixtures: q within 80 % of the limits, qd within 50 % of the velocity limits); the
best of R repeats is kept and the cost of the empty loop is subtracted. What remains still includes
the Python binding cost of each call (argument conversion, result wrapping), so this *overstates*
Pinocchio's C++ time. To bound that overhead, the script also times `pin.neutral` and
`pin.integrate` (trivial C++ work, same kind of arguments) and prints a column with the smallest of
those subtracted as well. Both columns are reported: "loop-subtracted" is what the brief asks for,
"binding-subtracted" is an estimate of the C++ time alone.

With `--cpp` (needs g++ and Eigen 3 headers, e.g. Debian's libeigen3-dev) the script also builds
pinocchio_bench.cpp against the headers of the installed `pin` wheel (header-only use of the
algorithms, -O3, same machine and compiler baseline as cargo's default x86-64 target), with the
model this script loaded from the URDF written into a generated header, checks the C++ ABA against
a fixture case, and prints the C++ timings: the honest column for a C++-to-Rust comparison.

The robot is the cutter: the URDF root (lwr_link_0 = MDH frame 0) is moved to [0, 0, 0.3105],
gravity [0, 0, -9.81], tool frame "tool", Jacobians in LOCAL_WORLD_ALIGNED (rows [v; w]).
"""
import json
import os
import subprocess
import sys
import tempfile
import time

import numpy as np
import pinocchio as pin

HERE = os.path.dirname(os.path.abspath(__file__))
URDF = os.path.normpath(os.path.join(HERE, "..", "..", "..", "reference", "lwr", "lwr_mdh.urdf"))
N = 4000
R = 50
SEED = 20130603


def build():
    model = pin.buildModelFromUrdf(URDF)
    model.jointPlacements[1] = pin.SE3(np.eye(3), np.array([0.0, 0.0, 0.3105])) * model.jointPlacements[1]
    model.gravity = pin.Motion(np.array([0.0, 0.0, -9.81]), np.zeros(3))
    return model, model.createData(), model.getFrameId("tool")


def timeit(fn, n=N, r=R):
    best = float("inf")
    for _ in range(r):
        t0 = time.perf_counter_ns()
        fn(n)
        best = min(best, (time.perf_counter_ns() - t0) / n)
    return best


def main():
    model, data, fid = build()
    if "--build-cpp" in sys.argv:
        outdir = sys.argv[sys.argv.index("--build-cpp") + 1]
        os.makedirs(outdir, exist_ok=True)
        print(build_cpp(model, outdir))
        return
    rng = np.random.default_rng(SEED)
    qmax = model.upperPositionLimit
    qdmax = model.velocityLimit
    taumax = model.effortLimit
    q = rng.uniform(-0.8 * qmax, 0.8 * qmax)
    v = rng.uniform(-0.5 * qdmax, 0.5 * qdmax)
    a = rng.uniform(-5.0, 5.0, 7)
    tau = rng.uniform(-0.3 * taumax, 0.3 * taumax)
    z = np.zeros(7)
    RF = pin.ReferenceFrame.LOCAL_WORLD_ALIGNED

    def empty(n):
        for _ in range(n):
            pass

    def neutral(n):
        for _ in range(n):
            pin.neutral(model)

    def integrate(n):
        for _ in range(n):
            pin.integrate(model, q, v)

    def fk(n):
        for _ in range(n):
            pin.forwardKinematics(model, data, q)

    def fk_jac_2calls(n):
        for _ in range(n):
            pin.computeJointJacobians(model, data, q)
            pin.getFrameJacobian(model, data, fid, RF)

    def fk_jac_1call(n):
        for _ in range(n):
            pin.computeFrameJacobian(model, data, q, fid, RF)

    def jdot_qd(n):
        for _ in range(n):
            pin.forwardKinematics(model, data, q, v, z)
            pin.getFrameClassicalAcceleration(model, data, fid, RF)

    def crba_local(n):
        for _ in range(n):
            pin.crba(model, data, q, pin.Convention.LOCAL)

    def crba_world(n):
        for _ in range(n):
            pin.crba(model, data, q, pin.Convention.WORLD)

    def rnea(n):
        for _ in range(n):
            pin.rnea(model, data, q, v, a)

    def nle(n):
        for _ in range(n):
            pin.nonLinearEffects(model, data, q, v)

    def gravity(n):
        for _ in range(n):
            pin.computeGeneralizedGravity(model, data, q)

    def aba_local(n):
        for _ in range(n):
            pin.aba(model, data, q, v, tau, pin.Convention.LOCAL)

    def aba_world(n):
        for _ in range(n):
            pin.aba(model, data, q, v, tau, pin.Convention.WORLD)

    t_empty = timeit(empty)
    overhead = min(timeit(neutral), timeit(integrate)) - t_empty
    rows = [
        ("fk", "forwardKinematics(q)", [fk]),
        ("fk_jacobian", "computeJointJacobians + getFrameJacobian | computeFrameJacobian (best)", [fk_jac_2calls, fk_jac_1call]),
        ("jdot_qd", "forwardKinematics(q, v, 0) + getFrameClassicalAcceleration", [jdot_qd]),
        ("crba", "crba (LOCAL | WORLD convention, best)", [crba_local, crba_world]),
        ("rnea", "rnea(q, v, a)", [rnea]),
        ("nle", "nonLinearEffects(q, v)", [nle]),
        ("gravity", "computeGeneralizedGravity(q)", [gravity]),
        ("aba", "aba (LOCAL | WORLD convention, best)", [aba_local, aba_world]),
    ]
    out = {"pinocchio": pin.__version__, "empty_loop_ns": t_empty, "binding_overhead_ns": overhead, "results": {}}
    print(f"pinocchio {pin.__version__}; empty loop {t_empty:.1f} ns/iter; "
          f"binding overhead estimate (neutral/integrate) {overhead:.1f} ns/call")
    print(f"{'algorithm':<12} {'loop-subtracted ns':>19} {'binding-subtracted ns':>22}  calls")
    for key, desc, fns in rows:
        ts = [timeit(f) - t_empty for f in fns]
        t = min(ts)
        ncalls = 2 if fns[ts.index(t)] in (fk_jac_2calls, jdot_qd) else 1
        tb = max(t - ncalls * overhead, 0.0)
        out["results"][key] = {"loop_subtracted_ns": t, "binding_subtracted_ns": tb, "what": desc,
                               "variants_ns": ts}
        print(f"{key:<12} {t:>19.1f} {tb:>22.1f}  {desc}")
    if "--cpp" in sys.argv:
        out["cpp_ns"] = run_cpp(model)
        print("C++ (best of 300 x 4000 calls, ns/call):")
        for k, t in out["cpp_ns"].items():
            print(f"  {k:<28} {t:8.1f}")
    if "--json" in sys.argv:
        print(json.dumps(out, indent=1))


def cpp_model_header(model):
    """C++ code that rebuilds `model` (joint placements, inertias, limits, tool frame, gravity)."""
    r = repr
    lines = ["#pragma once", "#include <pinocchio/multibody.hpp>",
             "inline void build_lwr_model(pinocchio::Model& model) {",
             "  using namespace pinocchio;", "  JointIndex parent = 0;", "  Eigen::Matrix3d R; Eigen::Vector3d p;"]
    for j in range(1, model.njoints):
        M = model.jointPlacements[j]
        I = model.inertias[j]
        Rm, pm, c, Ic = M.rotation, M.translation, I.lever, I.inertia
        lines.append("  R << " + ", ".join(r(float(x)) for x in Rm.flatten()) + ";")
        lines.append("  p << " + ", ".join(r(float(x)) for x in pm) + ";")
        lines.append(f'  parent = model.addJoint(parent, JointModelRZ(), SE3(R, p), "{model.names[j]}");')
        lines.append("  { Eigen::Matrix3d I; I << " + ", ".join(r(float(x)) for x in Ic.flatten()) + ";")
        lines.append(f"    model.appendBodyToJoint(parent, Inertia({r(float(I.mass))}, Eigen::Vector3d("
                     + ", ".join(r(float(x)) for x in c) + "), I), SE3::Identity()); }")
    lines.append("  model.effortLimit << " + ", ".join(r(float(x)) for x in model.effortLimit) + ";")
    lines.append("  model.velocityLimit << " + ", ".join(r(float(x)) for x in model.velocityLimit) + ";")
    lines.append("  model.lowerPositionLimit << " + ", ".join(r(float(x)) for x in model.lowerPositionLimit) + ";")
    lines.append("  model.upperPositionLimit << " + ", ".join(r(float(x)) for x in model.upperPositionLimit) + ";")
    tool = model.frames[model.getFrameId("tool")]
    t = tool.placement.translation
    lines.append(f'  model.addFrame(Frame("tool", {tool.parentJoint}, 0, SE3(Eigen::Matrix3d::Identity(), '
                 f'Eigen::Vector3d({r(float(t[0]))}, {r(float(t[1]))}, {r(float(t[2]))})), OP_FRAME));')
    lines.append("  model.gravity = Motion(Eigen::Vector3d(0.0, 0.0, -9.81), Eigen::Vector3d::Zero());")
    lines.append("}")
    # A fixture case, so that the C++ program can check that it runs the same model.
    fx = json.load(open(os.path.join(os.path.dirname(URDF), "fixtures.json")))
    case = next(c for c in fx["cases"] if c["name"] == "cutter_random_00")
    for key in ("q", "qd", "tau", "qdd_aba"):
        lines.append(f"static const double CHECK_{key.upper()}[7] = {{" + ", ".join(r(float(x)) for x in case[key]) + "};")
    return "\n".join(lines) + "\n"


def build_cpp(model, outdir):
    """Writes lwr_model.hpp into outdir and compiles pinocchio_bench.cpp to outdir/pinbench."""
    prefix = None
    for cand in [os.path.join(p, "cmeel.prefix") for p in sys.path]:
        if os.path.isdir(os.path.join(cand, "include", "pinocchio")):
            prefix = cand
            break
    if prefix is None:
        raise SystemExit("cannot find the pin wheel's cmeel.prefix/include")
    with open(os.path.join(outdir, "lwr_model.hpp"), "w") as f:
        f.write(cpp_model_header(model))
    exe = os.path.join(outdir, "pinbench")
    # Same definitions as pinocchio's exported CMake target, minus template instantiation (the
    # algorithms are compiled here, header-only, at -O3).
    cmd = ["g++", "-std=c++17", "-O3", "-DNDEBUG", "-DBOOST_MPL_CFG_NO_PREPROCESSED_HEADERS",
           "-DBOOST_MPL_LIMIT_LIST_SIZE=30", "-DBOOST_MPL_LIMIT_VECTOR_SIZE=30",
           "-DBOOST_FUSION_INVOKE_MAX_ARITY=12", "-Wno-deprecated-declarations",
           "-I", outdir, "-I", os.path.join(prefix, "include"), "-I", "/usr/include/eigen3",
           os.path.join(HERE, "pinocchio_bench.cpp"), "-o", exe]
    subprocess.run(cmd, check=True)
    return exe


def run_cpp(model):
    with tempfile.TemporaryDirectory() as tmp:
        exe = build_cpp(model, tmp)
        res = subprocess.run([exe], check=True, capture_output=True, text=True)
        sys.stderr.write(res.stderr)
        return json.loads(res.stdout)


if __name__ == "__main__":
    main()
