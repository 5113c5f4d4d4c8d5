"""scripts/experiment --sensed: ASM against SMC under perfect state, sensed state (the navigation
filter's estimate, config/paper-sensed) and sensed state with T200-like thruster dynamics (the
vehicle file's thruster_dynamics block: config/bluerov2's T200 lag, slew limit, dead band and
forward / reverse curves, scaled to the paper's 5000 N thrusters: t200_like_dynamics()), on the
paper's spiral and its medium disturbance.

The tracking error here is the TRUE one: the plant's state (state.csv) against the reference the
controller followed (controller_status.csv eta_d at the same sim time). The monitor's own
max_rel_error_pct is what the controller sees (η − η_d with η its input): under state_source:
estimate that is the estimate's error, not the vehicle's. Same definitions as the monitor
(monitor/run_metrics.h): relative error 100 · e_i / max_t |η_d,i| %, over t >= settle_after_s.
"""
import csv
import math
import os
import subprocess

CONDITIONS = {  # name: (state_source, T200-like thruster dynamics, description)
    "perfect": ("truth", False, "perfect state (the plant's true state)"),
    "sensed": ("estimate", False, "sensed state (EKF on DVL, depth, AHRS, USBL)"),
    "sensed-lag": ("estimate", True, "sensed state, T200-like thrusters (lag 0.15 s, slew "
                   "limit, dead band, curves)"),
}
HERE = os.path.dirname(os.path.abspath(__file__))
T200_VEHICLE = os.path.join(os.path.dirname(os.path.dirname(HERE)), "config", "bluerov2",
                            "vehicle.yaml")


def t200_like_dynamics(vehicle):
    """The BlueROV2's T200 thruster_dynamics block (config/bluerov2/vehicle.yaml: its datasheet
    curves, 0.15 s lag, 300 N/s slew limit, 2.793 N dead band) scaled to `vehicle`'s thrusters:
    forward commands and thrusts by max_forward_n / 51.4 N, reverse ones by max_reverse_n /
    39.9 N, the slew limit and the dead band by max_forward_n / 51.4 N; τ as it is. The same
    shape, lag and relative dead band (7 % of the range), on the vehicle's own limits."""
    import yaml
    with open(T200_VEHICLE) as f:
        t200 = yaml.safe_load(f)
    block = t200["thruster_dynamics"]
    fwd_max = block["forward"][-1]["thrust_n"]
    rev_max = block["reverse"][-1]["thrust_n"]
    thrusters = vehicle["thrusters"]
    forward = min(t["max_forward_n"] for t in thrusters)
    reverse = min(t["max_reverse_n"] for t in thrusters)
    kf, kr = forward / fwd_max, reverse / rev_max
    return {
        "time_constant_s": block["time_constant_s"],
        "slew_rate_n_s": round(block["slew_rate_n_s"] * kf, 1),
        "dead_band_n": round(block["dead_band_n"] * kr, 3),
        "forward": [{"command_n": round(p["command_n"] * kf, 3),
                     "thrust_n": min(round(p["thrust_n"] * kf, 3), forward)}
                    for p in block["forward"]],
        "reverse": [{"command_n": round(p["command_n"] * kr, 3),
                     "thrust_n": min(round(p["thrust_n"] * kr, 3), reverse)}
                    for p in block["reverse"]],
    }
LAWS = {"asm": "ASM, tuned gains", "smc": "traditional SMC (K sgn(s))"}
DISTURBANCE = "medium"
SETTLE_AFTER_S = 10.0
DURATION_S = 30.0


def plan():
    runs = []
    for cond, (source, t200, text) in CONDITIONS.items():
        for law, law_text in LAWS.items():
            runs.append({
                "name": f"{law}-{cond}", "controller": law, "disturbance": DISTURBANCE,
                "amplitude_n": None, "condition": cond,
                "description": f"{law_text}, {text}, disturbance {DISTURBANCE}",
                "duration_s": DURATION_S,
                "edits": {"controller": {"law": law, "gains": "tuned", "state_source": source},
                          "disturbance": {"model": {"preset": DISTURBANCE}}},
                "vehicle_edit": t200_like_dynamics if t200 else None,
                "skip": None,
            })
    return runs


def _read(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    header, body = rows[0], rows[1:]
    return {name: [float(r[i]) if r[i] not in ("asm", "smc", "open_loop", "spiral", "hold",
                                                  "waypoint") else r[i]
                   for r in body] for i, name in enumerate(header)}


def true_tracking(csv_dir):
    """Max relative and RMS true error per axis over t >= SETTLE_AFTER_S, and the series."""
    state = _read(os.path.join(csv_dir, "state.csv"))
    status = _read(os.path.join(csv_dir, "controller_status.csv"))
    truth = {t: (x, y, z, psi) for t, x, y, z, psi in
             zip(state["sim_time"], state["x"], state["y"], state["z"], state["psi"])}
    amplitude = [max(abs(v) for v in status[k]) or 1.0 for k in ("xd", "yd", "zd")]
    series = []
    for i, t in enumerate(status["sim_time"]):
        p = truth.get(t)
        if p is None:
            continue
        e = [p[0] - status["xd"][i], p[1] - status["yd"][i], p[2] - status["zd"][i]]
        epsi = math.remainder(p[3] - status["psid"][i], 2 * math.pi)
        series.append((t, *[100.0 * v / a for v, a in zip(e, amplitude)], *e, epsi))
    window = [s for s in series if s[0] >= SETTLE_AFTER_S]
    out = {"samples": len(window)}
    if window:
        out["max_rel_error_pct"] = {a: max(abs(s[1 + k]) for s in window)
                                    for k, a in enumerate("xyz")}
        out["rms_error_m"] = {a: math.sqrt(sum(s[4 + k] ** 2 for s in window) / len(window))
                              for k, a in enumerate("xyz")}
        out["max_yaw_error_rad"] = max(abs(s[7]) for s in window)
    return out, series


def nav_series(csv_dir):
    """t, e_x, e_y, e_z, e_psi, 3σ_x, 3σ_y, 3σ_z, 3σ_psi of the estimate against the truth."""
    path = os.path.join(csv_dir, "nav_state.csv")
    if not os.path.exists(path):
        return []
    state = _read(os.path.join(csv_dir, "state.csv"))
    nav = _read(path)
    truth = {t: (x, y, z, psi) for t, x, y, z, psi in
             zip(state["sim_time"], state["x"], state["y"], state["z"], state["psi"])}
    out = []
    for i, t in enumerate(nav["sim_time"]):
        p = truth.get(t)
        if p is None or nav["initialized"][i] != 1.0:
            continue
        out.append((t, nav["x"][i] - p[0], nav["y"][i] - p[1], nav["z"][i] - p[2],
                    math.remainder(nav["psi"][i] - p[3], 2 * math.pi),
                    3 * nav["sigma_x"][i], 3 * nav["sigma_y"][i], 3 * nav["sigma_z"][i],
                    3 * nav["sigma_psi"][i]))
    return out


def _write_dat(path, rows):
    with open(path, "w") as f:
        for r in rows:
            f.write(" ".join(f"{v:.6g}" for v in r) + "\n")


def _gnuplot(script):
    subprocess.run(["gnuplot"], input=script, text=True, check=True,
                   stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)


HEADER = ('set terminal pngcairo size {w},{h} font "DejaVu Sans,10" noenhanced\n'
          'set output "{png}"\nset grid\nset key outside bottom center horizontal\n')


def figures(out, results):
    """figS1: ASM's true relative error under the three conditions, SMC's beside it;
    figS2: the navigation error and the filter's 3σ (ASM, sensed)."""
    data = os.path.join(out, "figure-data")
    os.makedirs(data, exist_ok=True)
    ok = {r["name"] for r in results if r["status"] == "ok"}
    pngs = []
    colours = {"perfect": "black", "sensed": "blue", "sensed-lag": "red"}
    dats = {}
    for r in results:
        if r["name"] in ok:
            _, series = true_tracking(os.path.join(out, "runs", r["name"], "csv"))
            dats[r["name"]] = os.path.join(data, r["name"] + ".true.dat")
            _write_dat(dats[r["name"]], series)
    for law in LAWS:
        png = os.path.join(out, f"figS1-{law}-true-error.png")
        s = HEADER.format(w=1100, h=900, png=png)
        s += (f'set multiplot layout 3,1 title "{law.upper()}: true relative position error, '
              f'{DISTURBANCE} disturbance (perfect / sensed / sensed + lag)"\n'
              'set xlabel "t [s]"\n')
        for col, axis in [(2, "x"), (3, "y"), (4, "z")]:
            curves = [f'"{dats[f"{law}-{c}"]}" u 1:{col} w l lw 1.2 lc rgb "{colours[c]}" t "{c}"'
                      for c in CONDITIONS if f"{law}-{c}" in dats]
            if not curves:
                continue
            s += f'set ylabel "{axis}_e [%]"\nplot ' + ", ".join(curves) + "\n"
        s += "unset multiplot\n"
        if any(f"{law}-{c}" in dats for c in CONDITIONS):
            _gnuplot(s)
            pngs.append(png)
    if "asm-sensed" in ok:
        rows = nav_series(os.path.join(out, "runs", "asm-sensed", "csv"))
        if rows:
            dat = os.path.join(data, "asm-sensed.nav.dat")
            _write_dat(dat, rows)
            png = os.path.join(out, "figS2-navigation-error.png")
            s = HEADER.format(w=1100, h=1000, png=png)
            s += ('set multiplot layout 4,1 title "Navigation error (estimate − truth) and the '
                  'filter\'s ±3σ, ASM on the sensed state"\nset xlabel "t [s]"\n')
            for col, sig, label in [(2, 6, "x [m]"), (3, 7, "y [m]"), (4, 8, "z [m]"),
                                    (5, 9, "ψ [rad]")]:
                s += (f'set ylabel "{label}"\nplot "{dat}" u 1:{col} w l lc rgb "blue" t "error", '
                      f'"{dat}" u 1:{sig} w l dt 2 lc rgb "red" t "+3σ", '
                      f'"{dat}" u 1:(-${sig}) w l dt 2 lc rgb "red" t "-3σ"\n')
            s += "unset multiplot\n"
            _gnuplot(s)
            pngs.append(png)
    return pngs


def markdown(results, total_s):
    head = ("# ASM against SMC on sensed state (scripts/experiment --sensed)\n\n"
            f"The paper's spiral, {DISTURBANCE} disturbance, {DURATION_S:g} s in lockstep; errors "
            f"over t >= {SETTLE_AFTER_S:g} s. **True** error: the plant's state against η_d (not "
            "what the controller sees). Navigation: the estimate against the truth "
            "(rov_monitor summary.json `navigation`). Processes: " + (results[0].get("processes", "?") if results else "?") + ".\n\n"
            "| run | condition | true max rel. error x / y / z [%] | true rms x / y / z [m] | "
            "max yaw error [rad] | controller's own max rel. error x / y / z [%] | nav position "
            "RMS [m] | nav ψ RMS [deg] | NEES mean / in 95 % | wall [s] | status |\n"
            "|---|---|---|---|---|---|---|---|---|---|---|\n")
    rows = []
    for r in results:
        if r["status"] != "ok":
            rows.append(f"| {r['name']} | {r['condition']} | | | | | | | | "
                        f"{r.get('wall_time_s', 0):.1f} | FAILED: {r.get('reason')} |")
            continue
        t = r["true_tracking"]
        m = r["metrics"]
        nav = m.get("navigation") or {}
        rel = " / ".join(f"{t['max_rel_error_pct'][a]:.3f}" for a in "xyz")
        rms = " / ".join(f"{t['rms_error_m'][a]:.4f}" for a in "xyz")
        own = " / ".join(f"{m['max_rel_error_pct'][a]:.3f}" for a in "xyz")
        nav_pos = f"{nav['position_rms_m']:.3f}" if nav.get("samples") else "—"
        nav_psi = (f"{math.degrees(nav['rms']['psi']):.2f}" if nav.get("samples") else "—")
        nees = (f"{nav['mean_nees']:.1f} / {100 * nav['nees_inside_95']:.0f} %"
                if nav.get("samples") else "—")
        rows.append(f"| {r['name']} | {r['condition']} | {rel} | {rms} | "
                    f"{t['max_yaw_error_rad']:.4f} | {own} | {nav_pos} | {nav_psi} | {nees} | "
                    f"{r['wall_time_s']:.1f} | ok |")
    return head + "\n".join(rows) + f"\n\n{len(results)} runs in {total_s:.1f} s of wall time.\n"
