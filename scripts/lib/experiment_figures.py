"""The paper's Figures 3-6, ours, drawn with gnuplot from the runs' CSV records."""
import csv
import os
import subprocess

LEVEL_FORCE = {"small": 400, "medium": 800, "large": 1200}


def read_csv(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    header, body = rows[0], rows[1:]
    return {name: [float(r[i]) if r[i] not in ("asm", "smc", "spiral", "hold") else r[i]
                   for r in body] for i, name in enumerate(header)}


def write_dat(path, columns):
    with open(path, "w") as f:
        for row in zip(*columns):
            f.write(" ".join(f"{v:.6g}" for v in row) + "\n")


def _ok(results, name):
    return any(r["name"] == name and r["status"] == "ok" for r in results)


def _record(out, name, topic):
    return read_csv(os.path.join(out, "runs", name, "csv", topic + ".csv"))


def _tracking_dat(out, name, data_dir):
    """t x y z xd yd zd relx rely relz, relative error against max |η_d| over the run."""
    status = _record(out, name, "controller_status")
    amplitude = [max(abs(v) for v in status[k]) or 1.0 for k in ("xd", "yd", "zd")]
    rel = [[100.0 * e / a for e in status[k]] for k, a in zip(("ex", "ey", "ez"), amplitude)]
    pos = [[d + e for d, e in zip(status[k + "d"], status["e" + k])] for k in "xyz"]
    path = os.path.join(data_dir, f"{name}.track.dat")
    write_dat(path, [status["sim_time"], *pos, status["xd"], status["yd"], status["zd"], *rel])
    return path


def _thrust_dat(out, name, data_dir):
    thrust = _record(out, name, "thrust_cmd")
    path = os.path.join(data_dir, f"{name}.thrust.dat")
    write_dat(path, [thrust["sim_time"]] + [thrust[f"f{i}"] for i in range(1, 9)])
    return path


def _gnuplot(script, png):
    subprocess.run(["gnuplot"], input=script, text=True, check=True,
                   stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    return png


# 3D views: z is down, so it grows downwards; the key sits inside, where splot leaves room.
SPLOT_SETUP = ('set xlabel "x north [m]"; set ylabel "y east [m]"; set zlabel "z down [m]" rotate parallel\n'
               'set view 60,30; set ticslevel 0; set zrange [*:*] reverse; set key inside top left\n')

HEADER = ('set terminal pngcairo size {w},{h} font "DejaVu Sans,10" noenhanced\n'
          'set output "{png}"\nset grid\nset key outside bottom center horizontal\n')


def fig4(out, level, asm, smc, png):
    s = HEADER.format(w=1200, h=950, png=png)
    s += f'set multiplot layout 2,2 title "Fig. 4 (ours): spiral dive under the {LEVEL_FORCE[level]} N disturbance"\n'
    s += SPLOT_SETUP
    s += (f'splot "{asm}" u 5:6:7 w l lw 3 lc rgb "gray" t "desired", '
          f'"{asm}" u 2:3:4 w l lw 1.5 lc rgb "blue" t "ASM", "{smc}" u 2:3:4 w l lw 1 lc rgb "red" t "SMC"\n')
    s += 'set key outside bottom center horizontal\n'
    for (cx, cy, lx, ly, title) in [(2, 3, "x north [m]", "y east [m]", "x-y plane"),
                                    (2, 4, "x north [m]", "z down [m]", "x-z plane"),
                                    (3, 4, "y east [m]", "z down [m]", "y-z plane")]:
        rev = "set yrange [*:*] reverse" if ly.startswith("z") else "set yrange [*:*] noreverse"
        s += (f'set title "{title}"; set xlabel "{lx}"; set ylabel "{ly}"; {rev}\n'
              f'plot "{asm}" u {cx + 3}:{cy + 3} w l lw 3 lc rgb "gray" t "desired", '
              f'"{asm}" u {cx}:{cy} w l lw 1.5 lc rgb "blue" t "ASM", '
              f'"{smc}" u {cx}:{cy} w l lw 1 lc rgb "red" t "SMC"\n')
    s += "unset multiplot\n"
    return _gnuplot(s, png)


def fig5(out, level, asm, smc, png):
    s = HEADER.format(w=1100, h=900, png=png)
    s += f'set multiplot layout 3,1 title "Fig. 5 (ours): relative position error, {LEVEL_FORCE[level]} N disturbance"\n'
    s += 'set xlabel "t [s]"; set yrange [-5:5]\n'
    for col, axis in [(8, "x"), (9, "y"), (10, "z")]:
        s += (f'set ylabel "{axis}_e [%]"\n'
              f'plot "{smc}" u 1:{col} w l lw 1 lc rgb "red" t "SMC", '
              f'"{asm}" u 1:{col} w l lw 2 lc rgb "blue" t "ASM", '
              f'2 w l dt 2 lc rgb "black" t "±2 %", -2 w l dt 2 lc rgb "black" notitle\n')
    s += "unset multiplot\n"
    return _gnuplot(s, png)


def fig6(out, level, asm, smc, png):
    s = HEADER.format(w=1100, h=800, png=png)
    s += f'set multiplot layout 2,1 title "Fig. 6 (ours): the eight thrusts, {LEVEL_FORCE[level]} N disturbance"\n'
    s += 'set xlabel "t [s]"; set ylabel "thrust [N]"; set yrange [-5500:5500]\n'
    for path, name in [(smc, "traditional SMC"), (asm, "ASM")]:
        lines = ", ".join(f'"{path}" u 1:{i + 1} w l lw 1 t "T{i}"' for i in range(1, 9))
        s += f'set title "{name}"\nplot {lines}, 5000 w l dt 2 lc rgb "black" t "±5000 N", -5000 w l dt 2 lc rgb "black" notitle\n'
    s += "unset multiplot\n"
    return _gnuplot(s, png)


def fig3(out, data_dir, png):
    paths = {}
    for name in ("openloop-calm", "openloop-100n"):
        state = _record(out, name, "state")
        paths[name] = os.path.join(data_dir, f"{name}.state.dat")
        write_dat(paths[name], [state["sim_time"]] + [state[k] for k in
                                                     ("x", "y", "z", "u", "v", "w", "p", "q", "r")])
    calm, dist = paths["openloop-calm"], paths["openloop-100n"]
    s = HEADER.format(w=1200, h=900, png=png)
    s += 'set multiplot layout 2,2 title "Fig. 3 (ours): open loop, tau = [1000, 1000, 0, 0, 0, 100]"\n'
    s += SPLOT_SETUP
    s += f'splot "{calm}" u 2:3:4 w l lw 2 lc rgb "blue" t "no disturbance", "{dist}" u 2:3:4 w l lw 2 lc rgb "red" t "100 N disturbance"\n'
    s += 'set key outside bottom center horizontal\n'
    s += f'set title "x-y plane"; set size ratio -1\nplot "{calm}" u 2:3 w l lw 2 lc rgb "blue" t "no disturbance", "{dist}" u 2:3 w l lw 2 lc rgb "red" t "100 N"\nset size noratio\n'
    s += 'set key outside bottom center horizontal\n'
    for title, unit, names, first in [("linear velocity (body)", "m/s", "uvw", 5),
                                      ("angular velocity (body)", "rad/s", "pqr", 8)]:
        curves = []
        for k, (name, colour) in enumerate(zip(names, ("#1f77b4", "#2ca02c", "#d62728"))):
            curves.append(f'"{calm}" u 1:{first + k} w l lw 2 lc rgb "{colour}" t "{name}"')
            curves.append(f'"{dist}" u 1:{first + k} w l lw 1.5 dt 2 lc rgb "{colour}" '
                          f't "{name} (100 N)"')
        s += f'set title "{title}"; set xlabel "t [s]"; set ylabel "[{unit}]"\nplot {", ".join(curves)}\n'
    s += "unset multiplot\n"
    return _gnuplot(s, png)


def draw_all(out, results):
    """Draws every figure whose runs succeeded; returns the PNG paths."""
    data_dir = os.path.join(out, "plot-data")
    os.makedirs(data_dir, exist_ok=True)
    figures = []
    for level in LEVEL_FORCE:
        asm_name, smc_name = f"asm-{level}", f"smc-{level}"
        if not (_ok(results, asm_name) and _ok(results, smc_name)):
            continue
        asm, smc = _tracking_dat(out, asm_name, data_dir), _tracking_dat(out, smc_name, data_dir)
        figures.append(fig4(out, level, asm, smc, os.path.join(out, f"fig4_trajectory_{level}.png")))
        figures.append(fig5(out, level, asm, smc, os.path.join(out, f"fig5_relative_error_{level}.png")))
        asm_t, smc_t = _thrust_dat(out, asm_name, data_dir), _thrust_dat(out, smc_name, data_dir)
        figures.append(fig6(out, level, asm_t, smc_t, os.path.join(out, f"fig6_thrust_{level}.png")))
    if _ok(results, "openloop-calm") and _ok(results, "openloop-100n"):
        figures.append(fig3(out, data_dir, os.path.join(out, "fig3_open_loop.png")))
    return figures
