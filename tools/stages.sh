#!/bin/sh
# Data flows one way: a file of src/STAGE/ includes headers of its own
# stage and the stages before it only, in this order; app/ and the public
# headers (include/peel/) include the public headers alone. `make stages`
# (run by `make test`) fails, naming each include that breaks the order.
ORDER="core io shape scene model strip out run"
rank() { i=0; for s in $ORDER; do [ "$s" = "$1" ] && { echo $i; return; }; i=$((i + 1)); done; echo -1; }
bad=0
for f in src/*/*.c src/*/*.h src/*/*.cpp; do
  [ -f "$f" ] || continue
  st=$(echo "$f" | cut -d/ -f2)
  r=$(rank "$st")
  if [ "$r" -lt 0 ]; then echo "stages: $f: src/$st is not a stage (tools/stages.sh: $ORDER)"; bad=1; continue; fi
  for inc in $(sed -n 's/^[[:space:]]*#[[:space:]]*include[[:space:]]*"\([^"]*\)".*/\1/p' "$f"); do
    case $inc in
      peel/*) continue ;;
      */*) is=${inc%%/*} ;;
      *) echo "stages: $f includes \"$inc\": name private headers by their stage (\"stage/name.h\")"; bad=1; continue ;;
    esac
    ir=$(rank "$is")
    if [ "$ir" -lt 0 ] || [ "$ir" -gt "$r" ]; then
      echo "stages: $f (stage $st) includes $inc, of a later stage"; bad=1
    fi
  done
done
for f in app/*.c app/*.h include/peel/*.h; do
  [ -f "$f" ] || continue
  for inc in $(sed -n 's/^[[:space:]]*#[[:space:]]*include[[:space:]]*"\([^"]*\)".*/\1/p' "$f"); do
    case $f:$inc in
      *:peel/*) ;;
      app/*:*/*) echo "stages: $f includes \"$inc\": only the public headers (peel/*.h) and app's own"; bad=1 ;;
      app/*:*) [ -f "app/$inc" ] || { echo "stages: $f includes \"$inc\", not in app/"; bad=1; } ;;
      *) echo "stages: $f includes \"$inc\": only the public headers (peel/*.h)"; bad=1 ;;
    esac
  done
done
[ "$bad" -eq 0 ] && echo "stages: every include follows $ORDER"
exit $bad
