#!/bin/bash
# merge_bad_json.sh -- merge of a part that is not JSON
# expect: exit 2
# stderr: "p.json"
# present: p.json
# absent: out/m.json
echo "{ not json" > p.json
"$EHALAB" merge -o out/m.json p.json
