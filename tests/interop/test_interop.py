#!/usr/bin/python3
"""test_interop.py: issue 18 points 1-2 through the real binary.  coefficients.nc and rao.nc
are opened with xarray (python3-xarray, python3-netcdf4) and every value is checked against
coefficients.csv / rao.csv with the dof mapping of docs/interop.md (Surge = sway, Heave,
Pitch = -roll); the Froude-Krylov force against its closed form for a rectangle; the WAMIT
files .1, .3, .hst are read back and un-nondimensionalised with ULEN = 2.5 m (so a wrong power
of L shows) and compared with the CSVs and with the rectangle's hydrostatics written here.

usage: test_interop.py LEEWARD SOURCE_ROOT HAVE_NETCDF(0|1)
Exit 77 (skipped) when numpy/xarray/netCDF4 are missing from /usr/bin/python3."""
import cmath
import csv
import math
import os
import subprocess
import sys
import tempfile

LEEWARD, SOURCE, HAVE_NETCDF = sys.argv[1], sys.argv[2], sys.argv[3] == "1"
passed = failed = 0


def check(what, ok, detail=""):
    global passed, failed
    if ok:
        passed += 1
    else:
        failed += 1
        print(f"FAIL {what} {detail}")


def close(what, got, want, rel=2e-9, scale=0.0):
    """|got - want| <= rel * max(|want|, scale): scale is the size of the table the value
    belongs to, so that entries that are zero by symmetry compare at round-off"""
    lim = rel * max(abs(want), scale) + 1e-300
    ok = math.isfinite(abs(got)) and abs(got - want) <= lim
    check(what, ok, f"got {got!r} want {want!r} (diff {abs(got - want):.3g} > {lim:.3g})")


def run(args, expect_ok=True):
    p = subprocess.run([LEEWARD] + args, capture_output=True, text=True)
    if expect_ok and p.returncode != 0:
        print("command failed:", args, p.returncode, p.stderr)
    return p


def read_csv(path):
    with open(path) as f:
        return list(csv.DictReader(f))


SIGN = [1.0, 1.0, -1.0]           # section mode -> 3D dof (docs/interop.md)
LABEL = ["Surge", "Heave", "Pitch"]
MODE = [1, 3, 5]                  # WAMIT modes of sway, heave, roll
RHO, G, DEPTH, B, T, LENGTH, XC, ZC, ULEN = 1025.0, 9.80665, 2.35, 0.40, 0.10, 3.78, 0.0, 0.026, 2.5

HYDRO_CASE = f"""water: {{depth: {DEPTH}, density: {RHO}, gravity: {G}}}
section: {{shape: rectangle, breadth: {B}, draft: {T}, length: {LENGTH}}}
rotation_centre: {{x: {XC}, z: {ZC}}}
frequencies: {{hz: [0.25, 0.5, 0.8, 1.1, 1.6]}}
output: {{wamit_ulen: {ULEN}}}
"""
MASS, ZG, IG = 150.5 * 1.025, 0.026, 5.33
MOTION_CASE = f"""water: {{depth: {DEPTH}, density: {RHO}, gravity: {G}}}
section: {{shape: rectangle, breadth: {B}, draft: {T}}}
rotation_centre: {{x: {XC}, z: {ZC}}}
frequencies: {{hz: [0.3, 0.6, 0.9, 1.3]}}
body: {{mass: {MASS}, centre_of_gravity: {{x: 0.0, z: {ZG}}}, roll_inertia: {IG}, length: {LENGTH},
        allow_imbalance: true}}
mooring:
  lines:
    - {{name: seaward, count: 2, fairlead: {{x: -0.15, z: -0.10}}, anchor: {{x: -4.26, z: -2.35}},
       length: 4.7, weight_in_water: 1.09}}
    - {{name: lee, count: 2, fairlead: {{x: 0.15, z: -0.10}}, anchor: {{x: 4.26, z: -2.35}},
       length: 4.7, weight_in_water: 1.09}}
output: {{netcdf: true, wamit: flume, wamit_ulen: {ULEN}}}
"""


def froude_krylov(k):
    """F_j = -int p_I n_j dS on the rectangle, p_I = rho g cosh k(z+h)/cosh kh e^{ikx}, n out of
    the body; closed form written here (docs/conventions.md)"""
    b = B / 2
    zf = lambda z: math.cosh(k * (z + DEPTH)) / math.cosh(k * DEPTH)
    izf = lambda z: math.sinh(k * (z + DEPTH)) / (k * math.cosh(k * DEPTH))   # int zf dz
    izzf = lambda z: (z * math.sinh(k * (z + DEPTH)) / k - math.cosh(k * (z + DEPTH)) / k ** 2) \
        / math.cosh(k * DEPTH)                                               # int z zf dz
    side = izf(0.0) - izf(-T)                    # int_{-T}^0 zf dz
    zside = izzf(0.0) - izzf(-T)                 # int_{-T}^0 z zf dz
    e = lambda x: cmath.exp(1j * k * x)
    rg = RHO * G
    # left face x=-b, n=(-1,0); right x=b, n=(1,0); bottom z=-T, n=(0,-1)
    f1 = -rg * (e(-b) * side * (-1) + e(b) * side * 1)
    ibottom = (e(b) - e(-b)) / (1j * k)          # int_{-b}^{b} e^{ikx} dx
    ixbottom = (b * (e(b) + e(-b)) / (1j * k) - (e(b) - e(-b)) / (1j * k) ** 2)   # int x e^{ikx}
    f2 = -rg * zf(-T) * ibottom * (-1)
    # n3 = (x - xc) nz - (z - zc) nx: -(z - zc) nx on the faces, (x - xc) nz on the bottom
    f3 = -rg * (e(-b) * (zside - ZC * side) * 1 + e(b) * (zside - ZC * side) * (-1))
    f3 += -rg * zf(-T) * (ixbottom - XC * ibottom) * (-1)
    return [f1, f2, f3]


def merge_complex(da):
    """Capytaine's merge_complex_values for one variable: re + i im over the leading dim"""
    return da.sel(complex="re").values + 1j * da.sel(complex="im").values


def check_coefficients_nc(folder, xr, tag):
    rows = read_csv(os.path.join(folder, "coefficients.csv"))
    ds = xr.open_dataset(os.path.join(folder, "coefficients.nc"))
    n = len(rows)
    check(f"{tag}: omega has the csv's {n} rows", ds.sizes["omega"] == n)
    check(f"{tag}: dims", set(ds.dims) == {"complex", "omega", "radiating_dof", "influenced_dof",
                                           "wave_direction"}, str(ds.dims))
    check(f"{tag}: complex labels", list(ds["complex"].values) == ["re", "im"])
    check(f"{tag}: dof labels", list(ds["radiating_dof"].values) == LABEL and
          list(ds["influenced_dof"].values) == LABEL)
    check(f"{tag}: wave_direction 0", list(ds["wave_direction"].values) == [0.0])
    check(f"{tag}: complex leads", ds["excitation_force"].dims ==
          ("complex", "omega", "wave_direction", "influenced_dof"), str(ds["excitation_force"].dims))
    check(f"{tag}: added_mass dims", ds["added_mass"].dims ==
          ("omega", "radiating_dof", "influenced_dof"))
    for name in ("freq", "period", "wavenumber", "wavelength", "g", "rho", "water_depth"):
        check(f"{tag}: coordinate {name}", name in ds.coords)
    close(f"{tag}: attr rho", ds.attrs["rho"], RHO)
    close(f"{tag}: attr g", ds.attrs["g"], G)
    close(f"{tag}: attr water_depth", ds.attrs["water_depth"], DEPTH)
    close(f"{tag}: coord rho", float(ds["rho"]), RHO)
    check(f"{tag}: per_unit_length", int(ds.attrs["per_unit_length"]) == 1)
    close(f"{tag}: body_length", ds.attrs["body_length"], LENGTH)
    check(f"{tag}: leeward_version", len(ds.attrs["leeward_version"]) > 0)
    ex = merge_complex(ds["excitation_force"])[:, 0, :]
    fk = merge_complex(ds["Froude_Krylov_force"])[:, 0, :]
    df = merge_complex(ds["diffraction_force"])[:, 0, :]
    rr = merge_complex(ds["reflection_coefficient"])
    tt = merge_complex(ds["transmission_coefficient"])
    for i, r in enumerate(rows):
        f = float(r["f_hz"])
        sel = dict(omega=ds["omega"].values[i])
        close(f"{tag}: omega[{i}]", float(ds["omega"][i]), float(r["omega"]))
        close(f"{tag}: freq[{i}]", float(ds["freq"][i]), f)
        close(f"{tag}: period[{i}]", float(ds["period"][i]), 1.0 / f)
        close(f"{tag}: wavenumber[{i}]", float(ds["wavenumber"][i]), float(r["k0"]))
        close(f"{tag}: wavelength[{i}]", float(ds["wavelength"][i]), 2 * math.pi / float(r["k0"]))
        for name, col in (("added_mass", "mu"), ("radiation_damping", "lambda")):
            table = [[float(r[f"{col}_{k + 1}{j + 1}"]) for j in range(3)] for k in range(3)]
            scale = max(abs(v) for row in table for v in row)
            for j in range(3):
                for k in range(3):
                    got = float(ds[name].sel(radiating_dof=LABEL[j], influenced_dof=LABEL[k],
                                             **sel))
                    close(f"{tag}: {name}[{i}] rad {LABEL[j]} inf {LABEL[k]}", got,
                          SIGN[j] * SIGN[k] * table[k][j], scale=scale)
        fcsv = [complex(float(r[f"F{j + 1}_re"]), float(r[f"F{j + 1}_im"])) for j in range(3)]
        fscale = max(abs(v) for v in fcsv)
        fk_exact = froude_krylov(float(r["k0"]))
        for j in range(3):
            close(f"{tag}: excitation[{i}] {LABEL[j]}", ex[i, j], SIGN[j] * fcsv[j], scale=fscale)
            # the rectangle's FK force: quadrature against the closed form
            close(f"{tag}: Froude-Krylov[{i}] {LABEL[j]}", fk[i, j], SIGN[j] * fk_exact[j],
                  rel=1e-9, scale=fscale)
            close(f"{tag}: diffraction[{i}] {LABEL[j]}", df[i, j], ex[i, j] - fk[i, j],
                  scale=fscale)
        close(f"{tag}: R[{i}]", rr[i], complex(float(r["R_re"]), float(r["R_im"])), scale=1)
        close(f"{tag}: T[{i}]", tt[i], complex(float(r["T_re"]), float(r["T_im"])), scale=1)
    ds.close()


def read_wamit(path):
    with open(path) as f:
        return [line.split() for line in f if line.strip()]


def check_wamit_coefficients(rows, folder, prefix, tag):
    one = read_wamit(os.path.join(folder, prefix + ".1"))
    three = read_wamit(os.path.join(folder, prefix + ".3"))
    check(f"{tag}: .1 has 9 rows per frequency", len(one) == 9 * len(rows), str(len(one)))
    check(f"{tag}: .3 has 3 rows per frequency", len(three) == 3 * len(rows), str(len(three)))
    # index the csv by period
    by_period = {}
    for r in rows:
        by_period[1.0 / float(r["f_hz"])] = r
    mode_index = {m: q for q, m in enumerate(MODE)}

    def row_of(per):
        best = min(by_period, key=lambda p: abs(p - per))
        check(f"{tag}: period {per} is a case frequency", abs(best - per) <= 1e-8 * best)
        return by_period[best]

    for line in one:
        per, i, j, abar, bbar = float(line[0]), int(line[1]), int(line[2]), float(line[3]), \
            float(line[4])
        r = row_of(per)
        a, b = mode_index[i], mode_index[j]
        k = 3 + (i > 3) + (j > 3)           # WAMIT: rho L^3, L^4, L^5
        omega = 2 * math.pi / per
        s = SIGN[a] * SIGN[b] * LENGTH
        scale_mu = max(abs(float(r[f"mu_{p}{q}"])) for p in "123" for q in "123")
        scale_la = max(abs(float(r[f"lambda_{p}{q}"])) for p in "123" for q in "123")
        close(f"{tag}: .1 A {i}{j} at {per:.4g} s", abar * RHO * ULEN ** k,
              s * float(r[f"mu_{a + 1}{b + 1}"]), scale=LENGTH * scale_mu)
        close(f"{tag}: .1 B {i}{j} at {per:.4g} s", bbar * RHO * omega * ULEN ** k,
              s * float(r[f"lambda_{a + 1}{b + 1}"]), scale=LENGTH * scale_la)
    for line in three:
        per, beta, i = float(line[0]), float(line[1]), int(line[2])
        mod, pha, re, im = (float(v) for v in line[3:7])
        r = row_of(per)
        a = mode_index[i]
        m = 2 if i <= 3 else 3               # WAMIT: rho g A L^2, L^3
        check(f"{tag}: .3 beta 0", beta == 0.0)
        x = complex(re, im) * RHO * G * ULEN ** m
        want = SIGN[a] * LENGTH * complex(float(r[f"F{a + 1}_re"]), float(r[f"F{a + 1}_im"]))
        # WAMIT's e^{+i omega t}: the complex conjugate of leeward's (and Capytaine's)
        close(f"{tag}: .3 X{i} at {per:.4g} s", x, want.conjugate(), scale=abs(want))
        close(f"{tag}: .3 |X{i}| at {per:.4g} s", mod, abs(complex(re, im)), rel=1e-8)
        close(f"{tag}: .3 phase X{i} at {per:.4g} s", math.cos(math.radians(pha)) * mod, re,
              rel=1e-6, scale=mod)
        close(f"{tag}: .3 phase X{i} at {per:.4g} s (sin)", math.sin(math.radians(pha)) * mod, im,
              rel=1e-6, scale=mod)


def rectangle_hydrostatics():
    """C of the whole structure about (XC, ZC), section modes (docs/conventions.md, body.h):
    written here from the rectangle's geometry"""
    area, zb = B * T, -T / 2
    c = [[0.0] * 3 for _ in range(3)]
    c[1][1] = RHO * G * B * LENGTH
    c[1][2] = c[2][1] = RHO * G * B * (0.0 - XC) * LENGTH
    c[2][2] = RHO * G * (B ** 3 / 12 + B * XC ** 2 + area * (zb - ZC)) * LENGTH - MASS * G * (ZG - ZC)
    return c


def rectangle_mass():
    m = [[0.0] * 3 for _ in range(3)]
    m[0][0] = m[1][1] = MASS
    m[0][2] = m[2][0] = -MASS * (ZG - ZC)
    m[1][2] = m[2][1] = MASS * (0.0 - XC)
    m[2][2] = IG + MASS * ((0.0 - XC) ** 2 + (ZG - ZC) ** 2)
    return m


def check_hst(folder, prefix, tag):
    hst = read_wamit(os.path.join(folder, prefix + ".hst"))
    c = rectangle_hydrostatics()
    scale = max(abs(v) for row in c for v in row)
    mode_index = {m: q for q, m in enumerate(MODE)}
    check(f"{tag}: .hst 9 rows", len(hst) == 9, str(len(hst)))
    for line in hst:
        i, j, cbar = int(line[0]), int(line[1]), float(line[2])
        a, b = mode_index[i], mode_index[j]
        k = 2 + (i > 3) + (j > 3)            # rho g L^2, L^3, L^4 (not the added mass's powers)
        close(f"{tag}: .hst C{i}{j}", cbar * RHO * G * ULEN ** k, SIGN[a] * SIGN[b] * c[a][b],
              rel=1e-8, scale=scale)


def check_rao_nc(folder, xr, tag):
    rows = read_csv(os.path.join(folder, "rao.csv"))
    ds = xr.open_dataset(os.path.join(folder, "rao.nc"))
    check(f"{tag}: RAO dims", ds["RAO"].dims == ("complex", "omega", "radiating_dof"),
          str(ds["RAO"].dims))
    rao = merge_complex(ds["RAO"])
    for i, r in enumerate(rows):
        close(f"{tag}: omega[{i}]", float(ds["omega"][i]), float(r["omega"]))
        xi = [complex(float(r[f"xi{j + 1}_re"]), float(r[f"xi{j + 1}_im"])) for j in range(3)]
        for j in range(3):
            close(f"{tag}: RAO[{i}] {LABEL[j]}", rao[i, j], SIGN[j] * xi[j], scale=abs(xi[j]))
        close(f"{tag}: Kt[{i}]", float(ds["Kt"][i]), float(r["Kt"]))
        close(f"{tag}: Kr[{i}]", float(ds["Kr"][i]), float(r["Kr"]))
    c, m = rectangle_hydrostatics(), rectangle_mass()
    cs = max(abs(v) for row in c for v in row)
    ms = max(abs(v) for row in m for v in row)
    kpath = os.path.join(folder, "mooring_stiffness.csv")   # run writes it, motion does not
    kcsv = read_csv(kpath) if os.path.exists(kpath) else None
    for a in range(3):
        for b in range(3):
            s = SIGN[a] * SIGN[b]
            sel = dict(influenced_dof=LABEL[a], radiating_dof=LABEL[b])
            close(f"{tag}: hydrostatic_stiffness {a}{b}", float(ds["hydrostatic_stiffness"].sel(**sel)),
                  s * c[a][b], rel=1e-8, scale=cs)
            close(f"{tag}: inertia_matrix {a}{b}", float(ds["inertia_matrix"].sel(**sel)),
                  s * m[a][b], rel=1e-12, scale=ms)
            if kcsv:
                kk = [[float(kcsv[0][f"K_{p}{q}"]) for q in "123"] for p in "123"]
                ks = max(abs(v) for row in kk for v in row)
                close(f"{tag}: mooring_stiffness {a}{b}", float(ds["mooring_stiffness"].sel(**sel)),
                      s * kk[a][b], scale=ks)
    ds.close()


def check_capytaine_rao(folder, xr):
    """The equations of motion as a Capytaine user writes them from the two files
    (capytaine.post_pro.rao: [-w^2 (M + A) - i w B + C + K] X = F, the 3D dofs), with the 3D
    body's A, B, F = the per-unit-length values x body_length: the RAO must be rao.nc's, so
    the dof signs of every matrix and vector are consistent (no damping beyond potential flow
    in this case)"""
    import numpy as np
    co = xr.open_dataset(os.path.join(folder, "coefficients.nc"))
    ra = xr.open_dataset(os.path.join(folder, "rao.nc"))
    length = co.attrs["body_length"]
    order = dict(influenced_dof=LABEL, radiating_dof=LABEL)
    m = ra["inertia_matrix"].sel(**order).transpose("influenced_dof", "radiating_dof").values
    c = ra["hydrostatic_stiffness"].sel(**order).transpose("influenced_dof", "radiating_dof").values
    k = ra["mooring_stiffness"].sel(**order).transpose("influenced_dof", "radiating_dof").values
    ex = merge_complex(co["excitation_force"].sel(influenced_dof=LABEL))[:, 0, :]
    rao = merge_complex(ra["RAO"].sel(radiating_dof=LABEL))
    for i, w in enumerate(co["omega"].values):
        a = co["added_mass"].isel(omega=i).sel(**order).transpose("influenced_dof", "radiating_dof").values
        b = co["radiation_damping"].isel(omega=i).sel(**order).transpose("influenced_dof",
                                                                        "radiating_dof").values
        h = -w ** 2 * (m + length * a) - 1j * w * length * b + c + k
        x = np.linalg.solve(h, length * ex[i])
        for j in range(3):
            close(f"Capytaine-style RAO[{i}] {LABEL[j]}", x[j], rao[i, j], rel=1e-7,
                  scale=abs(rao[i, j]))
    co.close()
    ra.close()


def main():
    try:
        import numpy  # noqa: F401
        import xarray as xr
        import netCDF4  # noqa: F401
    except ImportError as e:
        print(f"SKIP: /usr/bin/python3 lacks {e.name} (apt-get install python3-xarray "
              "python3-netcdf4 python3-numpy)")
        return 77
    work = tempfile.mkdtemp(prefix="lw-interop-")
    hydro_case = os.path.join(work, "hydro.yaml")
    motion_case = os.path.join(work, "motion.yaml")
    with open(hydro_case, "w") as f:
        f.write(HYDRO_CASE)
    with open(motion_case, "w") as f:
        f.write(MOTION_CASE)

    if not HAVE_NETCDF:
        out = os.path.join(work, "no-netcdf")
        p = run(["hydro", hydro_case, "-o", out, "--netcdf"], expect_ok=False)
        check("without NetCDF: --netcdf refused (exit 8)", p.returncode == 8, str(p.returncode))
        check("without NetCDF: message", "built without NetCDF" in p.stderr, p.stderr)
        check("without NetCDF: no output folder", not os.path.exists(out))

    # 1. hydro --netcdf --wamit
    out = os.path.join(work, "hydro")
    args = ["hydro", hydro_case, "-o", out, "-q", "--wamit", "pontoon"]
    if HAVE_NETCDF:
        args.append("--netcdf")
    p = run(args)
    check("hydro --netcdf --wamit exits 0", p.returncode == 0, p.stderr)
    if p.returncode == 0:
        rows = read_csv(os.path.join(out, "coefficients.csv"))
        if HAVE_NETCDF:
            check_coefficients_nc(out, xr, "hydro")
        check_wamit_coefficients(rows, out, "pontoon", "hydro")
        check("hydro writes no .hst (no body)", not os.path.exists(os.path.join(out, "pontoon.hst")))
        summary = open(os.path.join(out, "summary.md")).read()
        check("hydro: summary.md lists the WAMIT files",
              "`pontoon.1`" in summary and "`pontoon.3`" in summary, summary)
        if HAVE_NETCDF:
            check("hydro: summary.md lists coefficients.nc", "`coefficients.nc`" in summary)

    # 1b. the same pontoon from the committed Gmsh mesh: the contour comes from the mesh's
    # body edges (their orientation is the mesh's), straight here, so the Froude-Krylov force
    # equals the rectangle's closed form as well
    if HAVE_NETCDF:
        gmsh_case = os.path.join(work, "gmsh.yaml")
        with open(gmsh_case, "w") as f:
            f.write(HYDRO_CASE.replace(
                f"shape: rectangle, breadth: {B}, draft: {T}",
                "shape: mesh, file: " + os.path.join(os.path.abspath(SOURCE), "mesh",
                                                      "flume_pontoon.msh")))
        out = os.path.join(work, "gmsh")
        p = run(["hydro", gmsh_case, "-o", out, "-q", "--netcdf"])
        check("hydro (Gmsh mesh) --netcdf exits 0", p.returncode == 0, p.stderr)
        if p.returncode == 0:
            ds = xr.open_dataset(os.path.join(out, "coefficients.nc"))
            fk = merge_complex(ds["Froude_Krylov_force"])[:, 0, :]
            check("Gmsh: the chord note", "leeward_note" in ds["Froude_Krylov_force"].attrs)
            for i, k in enumerate(ds["wavenumber"].values):
                exact = froude_krylov(float(k))
                scale = max(abs(v) for v in exact)
                for j in range(3):
                    close(f"Gmsh: Froude-Krylov[{i}] {LABEL[j]}", fk[i, j], SIGN[j] * exact[j],
                          rel=1e-9, scale=scale)
            ds.close()

    # 2. motion with output.netcdf / output.wamit from the case
    if HAVE_NETCDF:
        out = os.path.join(work, "motion")
        p = run(["motion", motion_case, "-o", out, "-q"])
        check("motion (case output keys) exits 0", p.returncode == 0, p.stderr)
        if p.returncode == 0:
            check_rao_nc(out, xr, "motion")
            check_hst(out, "flume", "motion")
        # 3. run: coefficients.nc and rao.nc of one run, WAMIT set complete
        out = os.path.join(work, "run")
        p = run(["run", motion_case, "-o", out, "-q"])
        check("run exits 0", p.returncode == 0, p.stderr)
        if p.returncode == 0:
            check_coefficients_nc(out, xr, "run")
            check_rao_nc(out, xr, "run")
            check_hst(out, "flume", "run")
            check_capytaine_rao(out, xr)
            summary = open(os.path.join(out, "summary.md")).read()
            check("run: summary.md lists the exports", all(f"`{n}`" in summary for n in (
                "coefficients.nc", "rao.nc", "flume.1", "flume.3", "flume.hst")), summary)
            check_wamit_coefficients(read_csv(os.path.join(out, "coefficients.csv")), out,
                                     "flume", "run")

    # 4. bad requests: refused before computing, nothing written
    nolen = os.path.join(work, "nolen.yaml")
    with open(nolen, "w") as f:
        f.write(HYDRO_CASE.replace(f", length: {LENGTH}", ""))
    out = os.path.join(work, "bad1")
    p = run(["hydro", nolen, "-o", out, "--wamit", "x"], expect_ok=False)
    check("--wamit without a length refused (exit 3)", p.returncode == 3, str(p.returncode))
    check("--wamit without a length: says section.length", "section.length" in p.stderr, p.stderr)
    check("--wamit without a length: nothing written", not os.path.exists(out))
    p = run(["hydro", hydro_case, "-o", out, "--wamit", "../x"], expect_ok=False)
    check("--wamit ../x refused", p.returncode == 3 and not os.path.exists(out), p.stderr)
    p = run(["mooring", motion_case, "-o", out, "--netcdf"], expect_ok=False)
    check("mooring --netcdf refused (exit 2)", p.returncode == 2, p.stderr)
    p = run(["hydro", hydro_case, "-o", out, "--wamit"], expect_ok=False)
    check("--wamit without a prefix (exit 2)", p.returncode == 2, p.stderr)
    both = os.path.join(work, "both.yaml")
    with open(both, "w") as f:
        f.write(MOTION_CASE.replace("shape: rectangle, breadth", "shape: rectangle, length: 3.0, breadth"))
    p = run(["motion", both, "-o", out], expect_ok=False)
    check("section.length != body.length refused (exit 3, at the key)",
          p.returncode == 3 and "section.length" in p.stderr and "both.yaml:2:" in p.stderr,
          p.stderr)
    wave = os.path.join(work, "nosection.yaml")
    with open(wave, "w") as f:
        f.write(f"water: {{depth: {DEPTH}}}\nmooring:\n" + MOTION_CASE.split("mooring:\n")[1]
                .split("output:")[0])
    p = run(["run", wave, "-o", out, "--netcdf", "--wamit", "x"], expect_ok=False)
    check("run --netcdf --wamit without a section refused (exit 3)",
          p.returncode == 3 and "needs a section" in p.stderr and not os.path.exists(out),
          p.stderr)
    ulen = os.path.join(work, "ulen.yaml")
    with open(ulen, "w") as f:
        f.write(HYDRO_CASE.replace(f"wamit_ulen: {ULEN}", "wamit_ulen: 0"))
    p = run(["hydro", ulen, "-o", out], expect_ok=False)
    check("output.wamit_ulen 0 refused (exit 3)", p.returncode == 3 and "wamit_ulen" in p.stderr,
          p.stderr)

    print(f"test_interop: {passed} passed, {failed} failed")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
