# A render farm through GNU parallel over ssh (docs/make.md, "A render
# farm"), sourced by tools/animate.sh (a film, one frame a job) and
# tools/figures.sh (make figures, one picture a job); installed as
# share/peel/farm.sh. Not run by itself.
#
# HOSTS is GNU parallel's --sshloginfile: one host a line (host,
# user@host, 4/host for 4 jobs at once, a whole ssh command such as
# `ssh -p 2222 host`). What the jobs need is staged here under $stage,
# relative paths only, and sent by rsync, into a folder of the run's own
# under the login's home on each host (removed at the end):
#   common/    what every job needs, once a host (--basefile): the job's
#              script, the .pov, peel's POV-Ray side, the settings header,
#              frames.inc, the -L folders, render.sh
#   sim/frames/NNNN, pics/NAME   what one job needs besides (--transferfile):
#              a frame's folder of the simulation, a picture's simulation
#   out/JOB/   what comes back (--return): image.png and POV-Ray's log
# The jobs run in common/, so that POV-Ray's messages name the .pov as
# here. Every host runs the command this computer would run, on the same
# bytes: the same POV-Ray gives the same pixels wherever it runs, so a job
# whose log names another POV-Ray version than this computer's is refused
# (another version may round differently).

# farm_need: parallel, rsync and HOSTS, or a message and 1
farm_need() {
  [ -f "$HOSTS" ] || { echo "peel: HOSTS='$HOSTS' is not a file (GNU parallel's --sshloginfile: one host a line)" >&2; return 1; }
  for c in parallel rsync; do
    command -v $c > /dev/null 2>&1 ||
      { echo "peel: a render farm (HOSTS=) needs GNU parallel and rsync here (Debian: parallel rsync openssh-client), and povray and rsync on every host" >&2; return 1; }
  done
  # this computer (":") has no farm's folder: its jobs would find nothing
  if grep -Eq '^[[:space:]]*([0-9]+/)?:[[:space:]]*$' "$HOSTS"; then
    echo "peel: HOSTS='$HOSTS' names this computer (':'): leave it out, a farm's jobs run on ssh hosts" >&2
    return 1
  fi
  farm_hosts=$(cd "$(dirname "$HOSTS")" && pwd)/$(basename "$HOSTS")
  farm_version=$(povray --version 2>&1 | sed -n 's/^POV-Ray \([0-9][^ ]*\).*/\1/p' | head -1)
  # the folder on the hosts, under the login's home: one of this run's own
  farm_wd=peel-farm.$(hostname 2>/dev/null || echo here).$$.$(date +%s)
}

# farm_quote WORD...: the words single-quoted for the job's script (none
# may hold a quote: every one was checked before it got here)
farm_quote() {
  for w in "$@"; do
    case $w in *"'"*) echo "peel: a POV-Ray argument with a quote cannot go to a farm: $w" >&2; return 1 ;; esac
    printf " '%s'" "$w"
  done
}

# farm_stage_libs ARG...: POV-Ray's further arguments with each +LDIR
# copied to common/libN and named so (the hosts have no such folder); the
# rewritten list, quoted for the job's script, in $farm_args
farm_stage_libs() {
  farm_args= k_=0
  for a in "$@"; do
    case $a in
      +L*)
        k_=$((k_ + 1))
        cp -R "${a#+L}" "$stage/common/lib$k_" || return 1
        farm_args="$farm_args +Llib$k_" ;;
      *) farm_args="$farm_args$(farm_quote "$a")" || return 1 ;;
    esac
  done
}

# farm_link FROM TO: TO a copy of the folder FROM, hard links where they can be
farm_link() { cp -Rl "$1" "$2" 2>/dev/null || { rm -rf "$2" && cp -R "$1" "$2"; }; }

# farm_run TRANSFER: GNU parallel over the hosts, in $stage, one job a line
# of $stage/jobs ({} is the line): common/ once a host, TRANSFER with each
# job, out/{} back; then the hosts' folders removed. Its messages go to
# $stage/parallel.log (a job that failed is told by its log, farm_check).
farm_run() {
  mkdir -p "$stage/out"
  rc_=0
  (cd "$stage" && parallel --will-cite --sshloginfile "$farm_hosts" --workdir "$farm_wd" --basefile common \
     --transferfile "$1" --return 'out/{}' --cleanup 'cd common && sh job.sh {}' < jobs 2> parallel.log) || rc_=$?
  parallel --will-cite --nonall --sshloginfile "$farm_hosts" rm -rf "$farm_wd" > /dev/null 2>&1 || true
  return $rc_
}

# farm_check WHAT JOB: the job's image came back, rendered by this
# computer's POV-Ray version; else the first error (kept_log: where the
# logs are kept), and 1
farm_check() {
  out_=$stage/out/$2
  if [ ! -f "$out_/image.png" ]; then
    if [ ! -f "$out_/log" ]; then
      tail -n 5 "$stage/parallel.log" | sed 's/^/parallel: /' >&2
      echo "peel: $1 did not come back from the farm: are the hosts of $HOSTS reachable by ssh without a password, with povray and rsync?" >&2
      return 1
    fi
    povlog_fail peel "$1 (on the farm)" "$(kept_log)" "$out_/log"
    return 1
  fi
  v_=$(sed -n 's/^Persistence of Vision(tm) Ray Tracer Version \([^ ]*\).*/\1/p' "$out_/log" | head -1)
  if [ "$v_" != "$farm_version" ]; then
    echo "peel: $1 was rendered on the farm by POV-Ray ${v_:-(unknown)}, not $farm_version as here: its bytes could differ, so it is refused (docs/make.md, \"A render farm\")" >&2
    return 1
  fi
}

# farm_film ARG...: the film's frames (animate.sh's variables), one a job,
# as $work/fNNNN.png; ARGs are POV-Ray's further arguments
farm_film() {
  farm_need || return 1
  mkdir -p "$work/stage/common/sim" "$work/stage/sim"
  stage=$(cd "$work/stage" && pwd)
  # the .pov under its own name, so that POV-Ray's messages name it
  pov_=$(basename "$POV")
  cp "$POV" "$stage/common/$pov_" && cp "$SETTINGS" "$stage/common/settings.inc" &&
    cp -R "${POVRAY:-povray}" "$stage/common/povray" && cp "$SIM/frames.inc" "$stage/common/sim/frames.inc" &&
    farm_link "$SIM/frames" "$stage/sim/frames" || return 1
  farm_stage_libs "$@" || return 1
  # the command animate.sh's render() runs, for one frame: the same
  # options, the same files (frames.inc in sim, its frame in ../sim)
  {
    echo '# one frame of the film (tools/farm.sh), run in common/: sh job.sh NNNN'
    echo 'k=$(expr "$1" + 0); o=../out/$1; mkdir -p "$o/f"'
    echo "povray -D$(farm_quote "+I$pov_") +O\"\$o/f/f.png\" +W$WIDTH +H$HEIGHT $POVQ +WT1 +FN16 +Lpovray +Lsim +L../sim" \
      "+HIsettings.inc Declare=Peel_Animate=1 +KFI1 +KFF$FRAMES +KI0 +KF1 +SF\$k +EF\$k$farm_args > \"\$o/log\" 2>&1 || exit 1"
    echo 'for f in "$o/f"/f*.png; do mv "$f" "$o/image.png"; done; rmdir "$o/f"'
  } > "$stage/common/job.sh"
  seq -f '%04g' 1 "$FRAMES" > "$stage/jobs"
  farm_run 'sim/frames/{}' || true # (what failed: the frames that did not come back)
  for j in $(cat "$stage/jobs"); do farm_check "$POV" "$j" || return 1; done
  povlog_warn peel "$stage/out/"*/log
  for j in $(cat "$stage/jobs"); do mv "$stage/out/$j/image.png" "$work/f$j.png"; done
}
