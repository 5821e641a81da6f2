# The POV-Ray options of the reference renders (tests/ref/*.png), in one
# place: the Makefile includes this file (make refresh-references) and
# tests/e2e/povray.sh reads it, so a reference and its check are rendered alike.
REF_TINY_POV = +WT1 +W240 +H160 +A0.1 +AM2 +R2
REF_FIGURE_POV = +WT1 +W160 +H120 -A
