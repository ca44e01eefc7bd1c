#!/bin/bash
# test_embed.sh BUILD_DIR LEEWARD CC [B_SANITIZE] (issue 16 point 5): libleeward installed with
# `meson install --destdir` into a temporary folder, a small program (embed_hydro.c) compiled
# against the installed headers and library only (pkg-config with PKG_CONFIG_PATH into the
# destdir; nothing from the source tree or the build folder), linked to the shared and to the
# static library, run on a case; its heave added mass per frequency must be the CLI's
# coefficients.csv column mu_22, and the installed headers must compile on their own.
set -u
build=$1 leeward=$2 cc=$3 sanitize=${4:-none}
# a library built with -Db_sanitize needs the program built with the same runtime
san=""
[ "$sanitize" != none ] && san="-fsanitize=$sanitize"
here=$(cd "$(dirname "$0")" && pwd)
passed=0 failed=0
ok() { echo "ok: $1"; passed=$((passed + 1)); }
bad() { echo "FAIL: $1"; failed=$((failed + 1)); }
finish() { echo "$passed passed, $failed failed"; [ "$failed" -eq 0 ]; exit $?; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

if meson install -C "$build" --destdir "$tmp/root" --no-rebuild --quiet >"$tmp/install.log" 2>&1
then ok "meson install --destdir"
else cat "$tmp/install.log"; bad "meson install --destdir"; finish; fi

pc=$(find "$tmp/root" -name leeward.pc | head -1)
if [ -n "$pc" ]; then ok "leeward.pc installed"; else bad "no leeward.pc under the destdir"; finish; fi
prefix=$(sed -n 's/^prefix=//p' "$pc")
export PKG_CONFIG_PATH=$(dirname "$pc")
unset PKG_CONFIG_LIBDIR
# meson test points LD_LIBRARY_PATH at the build folder: the installed library must be found alone
unset LD_LIBRARY_PATH
pkgc() { pkg-config --define-variable=prefix="$tmp/root$prefix" "$@" leeward; }
cflags=$(pkgc --cflags) libs=$(pkgc --libs) static_libs=$(pkgc --static --libs)
libdir=$(pkgc --variable=libdir)
case "$cflags $libs" in
  *"$tmp/root"*) ok "pkg-config points into the destdir ($cflags $libs)" ;;
  *) bad "pkg-config flags do not point into the destdir: $cflags $libs" ;;
esac
alone=1
for h in "$tmp/root$prefix"/include/leeward/*.h; do
  printf '#include <leeward/%s>\n' "$(basename "$h")" >"$tmp/one.c"
  "$cc" -std=c11 -Wall -Wextra -Werror $cflags -fsyntax-only "$tmp/one.c" 2>"$tmp/one.log" ||
    { cat "$tmp/one.log"; bad "installed header $(basename "$h") does not compile alone"; alone=0; }
done
[ "$alone" -eq 1 ] && ok "every installed header compiled alone"

# the program: only the installed headers (cflags) and library (libs); -Wl,-rpath so the
# shared build runs the installed libleeward.so, not the build folder's
if "$cc" -std=c11 -Wall -Wextra -Werror $san $cflags "$here/embed_hydro.c" -o "$tmp/embed_shared" \
     $libs -Wl,-rpath,"$libdir" 2>"$tmp/cc.log"
then ok "embed_hydro compiled and linked to the installed shared library"
else cat "$tmp/cc.log"; bad "embed_hydro against the shared library"; finish; fi
if ldd "$tmp/embed_shared" | grep -q "$tmp/root.*libleeward"; then ok "it loads the installed libleeward.so"
else ldd "$tmp/embed_shared"; bad "embed_hydro does not load the installed libleeward.so"; fi
if "$cc" -std=c11 -Wall -Wextra -Werror $san $cflags "$here/embed_hydro.c" -o "$tmp/embed_static" \
     -Wl,-Bstatic -lleeward -Wl,-Bdynamic $(echo "$static_libs" | sed 's/ -lleeward\b//') \
     2>"$tmp/cc_static.log"
then ok "embed_hydro linked to the installed static library"
else cat "$tmp/cc_static.log"; bad "embed_hydro against libleeward.a"; fi

cat >"$tmp/case.yaml" <<'YAML'
# the flume pontoon section at five frequencies
water: {depth: 2.35, density: 1000.0, gravity: 9.81}
section: {shape: rectangle, breadth: 0.40, draft: 0.10}
rotation_centre: {x: 0.0, z: 0.026}
frequencies: {from_hz: 0.4, to_hz: 1.2, count: 5}
method: fem
YAML
"$leeward" hydro "$tmp/case.yaml" -o "$tmp/cli" -q >"$tmp/cli.log" 2>&1 ||
  { cat "$tmp/cli.log"; bad "leeward hydro"; finish; }
# f_hz and mu_22 of the CLI's coefficients.csv, by column name
awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) col[$i] = i; next }
         { print $col["f_hz"] "," $col["mu_22"] }' "$tmp/cli/coefficients.csv" >"$tmp/cli.txt"
for kind in shared static; do
  [ -x "$tmp/embed_$kind" ] || continue
  if "$tmp/embed_$kind" "$tmp/case.yaml" >"$tmp/$kind.out" 2>"$tmp/$kind.err"; then
    head -1 "$tmp/$kind.out" | grep -qx "leeward $("$leeward" --version | cut -d' ' -f2)" &&
      ok "$kind: the installed version.h says the program's version" ||
      bad "$kind: version $(head -1 "$tmp/$kind.out") is not the program's"
    tail -n +2 "$tmp/$kind.out" >"$tmp/$kind.txt"
    if [ "$(wc -l <"$tmp/cli.txt")" -eq 5 ] && cmp -s "$tmp/cli.txt" "$tmp/$kind.txt"; then
      ok "$kind: mu_22 at the 5 frequencies is coefficients.csv's ($(sed -n 3p "$tmp/cli.txt"))"
    else
      diff "$tmp/cli.txt" "$tmp/$kind.txt"; bad "$kind: mu_22 differs from coefficients.csv"
    fi
  else
    cat "$tmp/$kind.err"; bad "embed_$kind failed on the case"
  fi
done
finish
