#!/bin/bash
# merge_no_output.sh -- merge without -o
# expect: exit 2
# stderr: "-o"
# present: p.json
echo "{}" > p.json
"$EHALAB" merge p.json
