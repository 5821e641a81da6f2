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
# every key of the schema table (src/scene/schema.c) is named in the
# README's "At a glance" and in docs/reference.md: a new key that the docs
# forget fails here
cli_docs_name_every_key() {
  keys=$(sed -n 's/^    [A-Z](\("[a-z_.]*"\).*/\1/p' "$top/src/scene/schema.c" | tr -d '"')
  n=0
  for k in $keys; do
    n=$((n + 1))
    grep -qF "\`$k\`" "$top/README.md" || fail "README.md does not name \`$k\`"
    grep -qF "$k" "$top/docs/reference.md" || fail "docs/reference.md does not name $k"
  done
  say "$n keys, each named in README.md and docs/reference.md"
  num "$n" ">=" 60
}
check "README.md and docs/reference.md name every scene key of the schema table" cli_docs_name_every_key
