/* embed_hydro.c: a program embedding libleeward as a user would: built by test_embed.sh
 * against the installed headers and library only (pkg-config), it reads a case, runs the
 * pipeline's sweep and prints, per frequency, f_hz and the heave added mass mu_22 in the
 * format of coefficients.csv (%.10g), for the test to compare with the CLI's file. */
#include <stdio.h>

#include <leeward/leeward.h>

int main(int argc, char **argv)
{
    if (argc != 2) {
        fprintf(stderr, "usage: embed_hydro CASE.yaml\n");
        return 2;
    }
    lw_error err = {0};
    lw_case c;
    if (lw_case_read_yaml(&c, argv[1], &err) < 0) {
        fprintf(stderr, "embed_hydro: %s\n", err.message);
        return 1;
    }
    lw_analysis *a = NULL;
    lw_hydro_point *p = NULL;
    int st = lw_hydro_compute(&c, c.n_frequencies, &a, &p, &err);
    if (st < 0) {
        fprintf(stderr, "embed_hydro: %s\n", err.message);
        lw_case_free(&c);
        return 1;
    }
    printf("leeward %s\n", LW_VERSION);
    for (int i = 0; i < c.n_frequencies; ++i)
        printf("%.10g,%.10g\n", p[i].f_hz, p[i].added_mass[1][1]);
    lw_free(p);
    lw_analysis_free(&a);
    lw_case_free(&c);
    return 0;
}
