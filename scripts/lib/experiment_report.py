"""results.md: the runs as a table, and the paper's claims beside our figures."""


def _fmt(value, digits=3):
    if value is None:
        return "—"
    if isinstance(value, float):
        return f"{value:.{digits}g}" if abs(value) < 1e4 else f"{value:.0f}"
    return str(value)


def _by_name(results):
    return {r["name"]: r for r in results}


def _metric(results, name, *keys):
    run = _by_name(results).get(name)
    if not run or run["status"] != "ok":
        return None
    value = run["metrics"]
    for k in keys:
        value = value.get(k) if isinstance(value, dict) else None
    return value


def _rel(results, name):
    v = [_metric(results, name, "max_rel_error_pct", a) for a in "xyz"]
    return "—" if None in v else " / ".join(f"{x:.2f}" for x in v)


def runs_table(results):
    head = ("| run | max rel. error x / y / z [%] | rms error x / y / z [m] | max yaw error [rad] "
            "| settle [s] | peak thrust [N] | chattering [N/s] | wall [s] | status |\n"
            "|---|---|---|---|---|---|---|---|---|\n")
    rows = []
    for r in results:
        if r["status"] != "ok":
            rows.append(f"| {r['name']} | | | | | | | {r['wall_time_s']:.1f} | "
                        f"FAILED: {r['reason']} (log: {r['log']}) |")
            continue
        m = r["metrics"]
        rms = " / ".join(f"{m['rms_error_m'][a]:.4f}" for a in "xyz")
        rows.append(f"| {r['name']} | {_rel(results, r['name'])} | {rms} | "
                    f"{_fmt(m['max_yaw_error_rad'])} | {_fmt(m['settle_time_s'])} | "
                    f"{m['peak_thrust_n']:.0f} | {m['chattering_n_per_s']:.0f} | "
                    f"{r['wall_time_s']:.1f} | ok |")
    return head + "\n".join(rows) + "\n"


def claims_table(results):
    def ratio(level):
        a = _metric(results, f"asm-{level}", "chattering_n_per_s")
        s = _metric(results, f"smc-{level}", "chattering_n_per_s")
        return "—" if not a or not s else f"1/{s / a:.0f}"

    def peak():
        peaks = [r["metrics"]["peak_thrust_n"] for r in results if r["status"] == "ok"]
        return "—" if not peaks else f"{max(peaks):.0f} N"

    open_loop = _by_name(results).get("openloop-calm", {}).get("steady_velocity")
    ol = "—" if not open_loop else (
        f"u {open_loop[0]:.3f}, v {open_loop[1]:.3f}, w {open_loop[2]:.3f} m/s, "
        f"r {open_loop[5]:.3f} rad/s")
    rows = [
        ("Traditional SMC, 400 N: x within ±8 %, y ±6 %, z ±4 %, not converging (Fig. 5a)",
         f"smc-small: {_rel(results, 'smc-small')} %"),
        ("ASM, 400 N and 800 N: each axis converges to ±2 % (Fig. 5a, 5b)",
         f"asm-small: {_rel(results, 'asm-small')} %; asm-medium: {_rel(results, 'asm-medium')} %"),
        ("ASM, 1200 N: errors increase, convergence poor, desired effect not achieved (Fig. 5c)",
         f"asm-large: {_rel(results, 'asm-large')} %"),
        ("ASM with Table 3 gains (the paper's own values)",
         f"asm_table3-medium: {_rel(results, 'asm_table3-medium')} %, chattering "
         f"{_fmt(_metric(results, 'asm_table3-medium', 'chattering_n_per_s'))} N/s"),
        ("ASM thrust smooth, SMC buffets (Fig. 6); ratio of chattering ASM/SMC",
         f"small {ratio('small')}, medium {ratio('medium')}, large {ratio('large')}"),
        ("Thrust within the 5000 N peak", f"max over all runs: {peak()}"),
        ("Model 20 % off, 1200 N (not in the paper)",
         f"asm-model20-large: {_rel(results, 'asm-model20-large')} %"),
        ("Open loop, τ = [1000, 1000, 0, 0, 0, 100]: u ≈ 0.7, v ≈ 0.6, w ≈ 0.2 m/s, "
         "r ≈ 0.11 rad/s (Fig. 3b)", f"openloop-calm, mean of the last 10 s: {ol}"),
    ]
    out = "| the paper says | we measure |\n|---|---|\n"
    return out + "\n".join(f"| {a} | {b} |" for a, b in rows) + "\n"


def markdown(results, total_s):
    ok = sum(r["status"] == "ok" for r in results)
    return (
        "# rovsim experiment results\n\n"
        f"{len(results)} runs ({ok} ok) in {total_s:.1f} s of wall time, every run in lockstep "
        "over the five processes on Fast DDS. Relative errors are max |e_i| / max |η_d,i| after "
        "10 s (DESIGN.md §6).\n\n## Runs\n\n" + runs_table(results) +
        "\n## The paper's claims beside ours\n\n" + claims_table(results))
