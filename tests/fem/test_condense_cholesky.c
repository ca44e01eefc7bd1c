/* test_condense_cholesky.c: the condensation of the interior (condense.h) with CHOLMOD's
 * supernodal Cholesky factorisation, columns solved in blocks, against UMFPACK's LU one
 * column at a time (lw_condensed_create_lu), on the flume pontoon's section.  Checks: S, H
 * and Y_b agree to 1e-11 of their scale; the exact identity of the Schur complement of a
 * Laplacian, S 1 = 0 (K1 1 = 0: the stiffness of a constant vanishes, and the interior
 * elimination keeps it) to 1e-11 of |S|; Y_b symmetric (K_II^{-1} is); one thread and two
 * give the same result bit for bit. */
#include <math.h>
#include <string.h>

#include "assemble.h"
#include "condense.h"
#include "harness.h"
#include "mesh_gen.h"

static double max_abs(const double *a, size_t n)
{
    double m = 0;
    for (size_t i = 0; i < n; ++i)
        m = fmax(m, fabs(a[i]));
    return m;
}

static double max_diff(const double *a, const double *b, size_t n)
{
    double m = 0;
    for (size_t i = 0; i < n; ++i)
        m = fmax(m, fabs(a[i] - b[i]));
    return m;
}

int main(void)
{
    lw_error err;
    lw_error_clear(&err);
    lw_mesh *mesh = NULL;
    /* the flume pontoon: B 0.4 m, T 0.1 m, h 2.35 m (data/flume_pontoon_hydro.yaml) */
    lw_rect_mesh_params mp = {.breadth = 0.4, .draft = 0.1, .depth = 2.35,
                              .radiation = LW_RADIATION_DTN};
    CHECK("mesh", lw_mesh_rectangle(&mesh, &mp, &err) == 0);
    lw_fem_system *sys = NULL;
    CHECK("assembly", mesh && lw_fem_system_create(&sys, mesh, 0.0, 0.0, 0, 40.0, &err) == 0);
    if (!sys) {
        lw_mesh_free(&mesh);
        return lw_test_finish("condense_cholesky");
    }
    lw_condensed *chol1 = NULL, *chol2 = NULL, *lu = NULL;
    CHECK("Cholesky, 1 thread", lw_condensed_create_threads(&chol1, sys, 1, NULL, NULL, &err) == 0);
    CHECK("Cholesky, 2 threads", lw_condensed_create_threads(&chol2, sys, 2, NULL, NULL, &err) == 0);
    CHECK("LU", lw_condensed_create_lu(&lu, sys, 2, &err) == 0);
    if (chol1 && chol2 && lu) {
        const size_t nk = (size_t)lu->n_kept, nb = (size_t)lu->n_body;
        CHECK("same kept and body nodes", chol1->n_kept == lu->n_kept && chol1->n_body == lu->n_body);
        printf("kept %zu, interior body nodes %zu, interior %d\n", nk, nb, lu->n_interior);
        double s_scale = max_abs(lu->schur, nk * nk);
        CHECK_CLOSE("S: Cholesky = LU", max_diff(chol1->schur, lu->schur, nk * nk) / s_scale, 0, 0,
                    1e-11);
        CHECK_CLOSE("H: Cholesky = LU",
                    max_diff(chol1->H, lu->H, nk * nb) / max_abs(lu->H, nk * nb), 0, 0, 1e-11);
        CHECK_CLOSE("Y_b: Cholesky = LU",
                    max_diff(chol1->Yb, lu->Yb, nb * nb) / max_abs(lu->Yb, nb * nb), 0, 0, 1e-11);
        double row = 0, asym = 0;
        for (size_t r = 0; r < nk; ++r) {
            double sum = 0;
            for (size_t c = 0; c < nk; ++c)
                sum += chol1->schur[r + nk * c];
            row = fmax(row, fabs(sum));
        }
        for (size_t r = 0; r < nb; ++r)
            for (size_t c = 0; c < nb; ++c)
                asym = fmax(asym, fabs(chol1->Yb[r + nb * c] - chol1->Yb[c + nb * r]));
        CHECK_CLOSE("S 1 = 0 (Laplacian)", row / s_scale, 0, 0, 1e-11);
        CHECK_CLOSE("Y_b symmetric", asym / max_abs(chol1->Yb, nb * nb), 0, 0, 1e-12);
        CHECK("1 and 2 threads bit for bit",
              memcmp(chol1->schur, chol2->schur, nk * nk * sizeof *chol1->schur) == 0 &&
                  memcmp(chol1->H, chol2->H, nk * nb * sizeof *chol1->H) == 0 &&
                  memcmp(chol1->Yb, chol2->Yb, nb * nb * sizeof *chol1->Yb) == 0);
    }
    lw_condensed_free(&chol1);
    lw_condensed_free(&chol2);
    lw_condensed_free(&lu);
    lw_fem_system_free(&sys);
    lw_mesh_free(&mesh);
    return lw_test_finish("condense_cholesky");
}
