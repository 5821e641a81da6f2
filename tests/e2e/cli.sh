# ---- the command line ----

cli_help() {
  "$PEEL" --help >"$T/help.txt"
  has "$T/help.txt" 'usage: peel SCENE'
}
cli_help_names_every_option() {
  "$PEEL" --help >"$T/help.txt"
  for o in --out --seed --set --prefix --export --print-scene --check --debug \
    --frames --max-memory --max-output --threads --quiet --help --version; do
    has -F "$T/help.txt" "$o"
  done
}
cli_version() {
  "$PEEL" --version >"$T/version.txt"
  has "$T/version.txt" '^peel [0-9]'
}
cli_no_scene() { exits 2 "$PEEL"; }
cli_unknown_option() { exits 2 "$PEEL" tests/scenes/tiny.scene --frobnicate 2>/dev/null; }
cli_print_scene_reads_back() {
  "$PEEL" tests/scenes/tiny.scene --print-scene >"$T/p1.scene"
  "$PEEL" "$T/p1.scene" --print-scene >"$T/p2.scene"
  sed 's/^name = .*//' "$T/p1.scene" >"$T/p1"
  sed 's/^name = .*//' "$T/p2.scene" >"$T/p2"
  same "$T/p1" "$T/p2"
}

check "--help exits 0 and shows usage" cli_help
check "--help names every option" cli_help_names_every_option
check "--version names the version" cli_version
check "no scene is bad usage (exit 2)" cli_no_scene
check "an unknown option is bad usage (exit 2)" cli_unknown_option
check "--print-scene output reads back and prints the same" cli_print_scene_reads_back
