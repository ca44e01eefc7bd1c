# issue 16 point 5 (suite 'embed'): libleeward installed into a temporary destdir and used by
# a small program built against the installed headers and library only (test_embed.sh); in a
# sanitizer build the program is compiled with the same -fsanitize (the library needs its runtime)
test('embed', find_program('bash'),
  args : [files('test_embed.sh'), meson.project_build_root(), leeward_exe.full_path(),
    cc.cmd_array()[0], get_option('b_sanitize')],
  depends : [leeward_exe, leeward_lib.get_shared_lib(), leeward_lib.get_static_lib()],
  suite : 'embed', timeout : 300)
