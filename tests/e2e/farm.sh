# ---- a render farm for real (tools/farm.sh, docs/make.md "A render
# farm"): an sshd of its own on localhost, a throwaway key, GNU parallel
# over it; what the farm renders must be the local bytes ----

# farm_sshd: an sshd on 127.0.0.1 and a high port, its own config and keys
# under $T/ssh, and the hosts file $T/ssh/hosts that reaches it; stopped at
# the end of this topic
farm_sshd() {
  d=$T/ssh
  mkdir -p "$d" && chmod 700 "$d"
  ssh-keygen -q -t ed25519 -N '' -f "$d/host_key" >/dev/null
  ssh-keygen -q -t ed25519 -N '' -f "$d/user_key" >/dev/null
  cp "$d/user_key.pub" "$d/authorized_keys" && chmod 600 "$d/authorized_keys"
  mkdir -p /run/sshd 2>/dev/null || true # (its privilege separation folder)
  # a free port: tried from one the process number picks
  port=$((20000 + $$ % 20000))
  for _try in 1 2 3 4 5 6 7 8; do
    cat >"$d/sshd_config" <<EOF
Port $port
ListenAddress 127.0.0.1
HostKey $d/host_key
AuthorizedKeysFile $d/authorized_keys
PidFile $d/sshd.pid
PasswordAuthentication no
KbdInteractiveAuthentication no
PermitRootLogin prohibit-password
StrictModes no
UsePAM no
EOF
    # (it binds its port before it detaches: a port in use fails here)
    if "$(command -v sshd)" -f "$d/sshd_config" -E "$d/sshd.log" </dev/null >/dev/null 2>&1 3>&-; then break; fi
    port=$((port + 1))
  done
  # the detached sshd writes its pid file soon after
  for _w in 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20; do
    [ -s "$d/sshd.pid" ] && break
    sleep 0.25
  done
  [ -s "$d/sshd.pid" ] || { cat "$d/sshd.log" >&3; fail "sshd did not start"; }
  # one host of one job at a time: the three frames go one after another
  echo "1/ssh -p $port -i $d/user_key -o StrictHostKeyChecking=no -o UserKnownHostsFile=/dev/null -o BatchMode=yes -o LogLevel=ERROR $(id -un)@127.0.0.1" >"$d/hosts"
  ssh -p "$port" -i "$d/user_key" -o StrictHostKeyChecking=no -o UserKnownHostsFile=/dev/null -o BatchMode=yes \
    -o LogLevel=ERROR "$(id -un)@127.0.0.1" true || { cat "$d/sshd.log" >&3; fail "ssh to the sshd failed"; }
  echo "$d/hosts"
}
# the farm's tools, or the check is skipped
farm_needs() {
  for c in sshd ssh ssh-keygen parallel rsync; do
    need "$c" "a render farm: Debian openssh-server openssh-client parallel rsync"
  done
  require povray
  [ "$(id -u)" -eq 0 ] || [ -d /run/sshd ] || skip_here "sshd needs /run/sshd (run as root)"
}
# (the sshd's files are at a fixed place, $T/ssh, not the fixture's folder:
# the fixture's is renamed once made, and sshd reads them as it goes)
fixture_farm() {
  fixture farm farm_sshd >/dev/null
  echo "$T/ssh/hosts"
}

# make door.mp4 HOSTS=: the film of the farm is the local film, byte for byte
farm_film() {
  farm_needs
  need ffmpeg
  hosts=$(fixture_farm)
  p=$(project proj-farm)
  make -s -C "$p" door.mp4 FRAMES=3 WIDTH=48 HEIGHT=36 QUALITY=draft >/dev/null
  mv "$p/door.mp4" "$T/door-local.mp4"
  # the farm folders already on the host (another run's, at the same time)
  ls -d "$HOME"/peel-farm.* 2>/dev/null | sort >"$T/farm.before"
  make -s -C "$p" door.mp4 FRAMES=3 WIDTH=48 HEIGHT=36 QUALITY=draft HOSTS="$hosts" >"$T/farm.out" 2>&1 ||
    { cat "$T/farm.out" >&3; fail "make door.mp4 HOSTS= failed"; }
  has "$T/farm.out" "on the hosts of $hosts"
  same "$T/door-local.mp4" "$p/door.mp4"
  # nothing left on the host (the login's home) or here
  ls -d "$HOME"/peel-farm.* 2>/dev/null | sort | comm -13 "$T/farm.before" - >"$T/farm.left"
  if [ -s "$T/farm.left" ]; then cat "$T/farm.left" >&3; fail "the farm's folder is left on the host (above)"; fi
  if ls -A "$p/build/render" | grep '^anim\.' >&3; then fail "the film's scratch is left (above)"; fi
}
# the film's frames through peel-film -S (the frames side by side), and a
# scene that fails on the farm told as here: its first error, a hint
farm_film_tool() {
  farm_needs
  hosts=$(fixture_farm)
  mkdir -p "$T/ff" && cd "$T/ff"
  "$PEEL" "$top/tests/scenes/tiny.scene" --frames 3 --out sim --quiet
  cp "$top/tests/scenes/tiny_film.pov" film.pov
  sh "$top/tools/film.sh" -W 40 -H 30 film.pov sim local.png >/dev/null
  sh "$top/tools/film.sh" -W 40 -H 30 -S "$hosts" film.pov sim farm.png >film.out 2>&1 || { cat film.out >&3; fail "peel-film -S failed"; }
  same local.png farm.png
  sed 's/tiny_b_Object/tiny_c_Object/' film.pov >typo.pov
  exits 1 env TMPDIR="$T" sh "$top/tools/film.sh" -W 40 -H 30 -S "$hosts" typo.pov sim typo.png 2>typo.err
  has -F typo.err "peel: POV-Ray failed on typo.pov (on the farm): File 'typo.pov' line 13: Parse Error: Expected 'object', undeclared identifier 'tiny_c_Object' found instead"
  count_is 1 typo.err 'hint: '
  absent typo.png
}
# make farm-pictures (what make figures HOSTS= runs): a still of the farm,
# final quality (two bands on the host), is the local one
farm_pictures() {
  farm_needs
  hosts=$(fixture_farm)
  p=$(project proj-farm-pictures)
  make -s -C "$p" plain.png WIDTH=64 HEIGHT=48 >/dev/null
  mv "$p/plain.png" "$T/plain-local.png"
  make -s -C "$p" farm-pictures PICTURES=plain.png WIDTH=64 HEIGHT=48 HOSTS="$hosts" >"$T/pictures.out" 2>&1 ||
    { cat "$T/pictures.out" >&3; fail "make farm-pictures failed"; }
  has "$T/pictures.out" 'plain.png (on the farm)'
  same "$T/plain-local.png" "$p/plain.png"
  # up to date: nothing to send
  make -s -C "$p" farm-pictures PICTURES=plain.png WIDTH=64 HEIGHT=48 HOSTS="$hosts" >"$T/pictures2.out" 2>&1
  has "$T/pictures2.out" 'every picture is up to date'
  not make -s -C "$p" farm-pictures PICTURES='plain.png;x' HOSTS="$hosts" >/dev/null 2>&1
  not make -s -C "$p" figures HOSTS="$T/no-such-hosts" >"$T/nohosts.out" 2>&1
  has "$T/nohosts.out" 'is not a file'
}

check "make door.mp4 HOSTS=: three frames rendered over ssh (a throwaway sshd) give the local film's bytes" farm_film
check "peel-film -S: the farm's frames are the local ones; a scene's error on the farm is its first error and a hint" farm_film_tool
check "make farm-pictures (make figures HOSTS=): a final still rendered on the farm is the local picture's bytes" farm_pictures
[ ! -s "$T/ssh/sshd.pid" ] || kill "$(cat "$T/ssh/sshd.pid")" 2>/dev/null || true
