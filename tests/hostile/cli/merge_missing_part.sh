#!/bin/bash
# merge_missing_part.sh -- merge of a part that does not exist
# expect: exit 2
# stderr: "nope.json"
# absent: out/m.json
"$EHALAB" merge -o out/m.json nope.json
