# POV-Ray's logs read for what a user needs from them, sourced by
# tools/render.sh (peel-render) and tools/animate.sh (make NAME.mp4,
# peel-film); installed as share/peel/povlog.sh. Not run by itself.
#
# POV-Ray writes a message as "File 'x.pov' line N: Parse Warning: ..." or
# "... Parse Error: ..." (a "Possible Parse Error" is a warning: the parse
# goes on), wrapped at 80 columns with the rest on lines that start with one
# space; between them, banners and statistics nobody needs. Several
# processes render one picture or film (bands, frames), and each parses the
# scene, so the same warning is in every log: it is shown once.

# Every message of the logs, its wrapped lines joined, one a line.
povlog_messages() {
  awk '
    function flush() { if (msg != "") print msg; msg = "" }
    /^ [^ ]/ && msg != "" { msg = msg $0; next }
    { flush() }
    /(Warning|Error):( |$)/ { msg = $0 }
    END { flush() }' "$@"
}

# The warnings of the logs, each once, in the order they were first written.
povlog_warnings() {
  povlog_messages "$@" | awk '(/Warning: / || /Possible [A-Za-z ]*Error: /) && !seen[$0]++'
}

# The first error of the logs (file, line and what); when POV-Ray stopped
# on a "Possible" one (a file it cannot find: "Fatal error in parser:
# Cannot open file"), that one; a log without any (POV-Ray killed, or
# failing before it parses) gives its last line.
povlog_error() {
  e=$(povlog_messages "$@" | awk '/Error: / && !/Possible [A-Za-z ]*Error: / {print; exit}')
  [ -n "$e" ] || e=$(povlog_messages "$@" | awk '/Possible [A-Za-z ]*Error: / {print; exit}')
  if [ -z "$e" ]; then
    e=$(cat "$@" 2>/dev/null | awk 'NF {last = $0} END {print last}')
  fi
  printf '%s\n' "${e:-POV-Ray wrote nothing}"
}

# A hint for the error ($1), when it has a common cause; nothing otherwise.
povlog_hint() {
  case $1 in
    *"Cannot open include file "*|*"Cannot find file '"*)
      f=$(printf '%s\n' "$1" | sed -n "s/.*Cannot open include file \\(.*\\)\\.\$/\\1/p; s/.*Cannot find file '\\([^']*\\)'.*/\\1/p" | head -1)
      case $f in
        *.png|*.PNG)
          echo "'$f' is not on POV-Ray's library path: a simulation's masks are found as its NAME.inc is, so pass -L with the simulation's folder (or run peel first); an image of your own: -L its folder, or its path" ;;
        peel.inc|peel_*.inc|daylight.inc|hardware.inc|crazed.inc|edges.inc|panels.inc|materials/*)
          echo "'$f' is one of peel's POV-Ray files: pass -L with their folder (povray/ in the checkout, share/peel/povray where peel is installed)" ;;
        *)
          echo "'$f' is not on POV-Ray's library path: if it is a simulation's NAME.inc or frames.inc, run peel first (peel SCENE --out DIR) and pass -L DIR; otherwise pass -L with the folder that holds it, or write its path in the #include" ;;
      esac ;;
    *"undeclared identifier '"*_Object"'"*|*"undeclared identifier '"*_Mask"'"*)
      echo "the simulation's NAME.inc declares NAME_Object and NAME_SURFACE_Object for its surfaces: is it included after peel.inc, and are the scene's and surfaces' names right (the top of NAME.inc lists them)?" ;;
  esac
}

# The report of a failed render: the first error, a hint, where the logs
# are. povlog_fail ME WHAT KEPT LOG...: WHAT is what failed (the scene's
# name), KEPT where the whole logs are kept (the LOGs are copied there).
povlog_fail() {
  me_=$1 what_=$2 kept_=$3
  shift 3
  cat "$@" > "$kept_" 2>/dev/null || kept_=
  err_=$(povlog_error "$@")
  echo "$me_: POV-Ray failed on $what_: $err_" >&2
  hint_=$(povlog_hint "$err_")
  [ -z "$hint_" ] || echo "$me_: hint: $hint_" >&2
  [ -z "$kept_" ] || echo "$me_: POV-Ray's whole logs: $kept_" >&2
}

# The warnings of a render, each once, on standard error.
povlog_warn() { # povlog_warn ME LOG...
  me_=$1
  shift
  povlog_warnings "$@" | sed "s|^|$me_: POV-Ray: |" >&2
}
