/* fuzz_gmsh.c: libFuzzer harness for the Gmsh MSH 2.2 reader (lw_mesh_read_gmsh_buffer).
 * Any input must give a status (never a crash, a leak or undefined behaviour); on success
 * the mesh must be self-consistent (node indices in range).
 *
 * Built by meson only with clang and -Dfuzz=true (when that option exists); by hand:
 *   cd CHECKOUT   # the repository's top folder
 *   clang -std=c11 -g -O1 -fsanitize=fuzzer,address,undefined -D_POSIX_C_SOURCE=200809L \
 *     -D_DEFAULT_SOURCE -Iinclude/leeward -Isrc/core -Isrc/fem -Isrc/meshio tests/meshio/fuzz_gmsh.c \
 *     src/meshio/mesh_gmsh.c src/fem/mesh.c src/fem/q8.c src/fem/geom.c src/fem/quadrature.c \
 *     src/core/lw_error.c src/core/lw_alloc.c -lm -o fuzz_gmsh
 *   cp -r tests/meshio/bad corpus
 *   ./fuzz_gmsh -max_total_time=60 -max_len=8192 corpus
 * (the seeds are tests/meshio/bad/, written by test_mesh_gmsh --write-bad). */
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>

#include "mesh.h"
#include "mesh_gmsh.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    lw_error err = {0};
    lw_mesh *mesh = NULL;
    int status = lw_mesh_read_gmsh_buffer(&mesh, "fuzz.msh", (const char *)data, size, 0.0, &err);
    if (status == LW_OK) {
        for (int i = 0; i < 8 * mesh->n_elems; ++i)
            if (mesh->elem_nodes[i] < 0 || mesh->elem_nodes[i] >= mesh->n_nodes)
                abort();
        for (int i = 0; i < 3 * mesh->n_edges; ++i)
            if (mesh->edge_nodes[i] < 0 || mesh->edge_nodes[i] >= mesh->n_nodes)
                abort();
    } else if (mesh != NULL || err.message[0] == '\0') {
        abort(); /* a failure leaves no mesh and always says why */
    }
    lw_mesh_free(&mesh);
    return 0;
}
