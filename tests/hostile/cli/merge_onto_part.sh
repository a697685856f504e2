#!/bin/bash
# merge_onto_part.sh -- merge -o naming one of its parts: refused or the part read whole first, never half-written
# expect: exit 0
# stdout: "status 2" "{\"format\":\"x\"}"
# present: p.json
echo "{\"format\":\"x\"}" > p.json
"$EHALAB" merge -o p.json p.json
echo "status $?"
cat p.json
