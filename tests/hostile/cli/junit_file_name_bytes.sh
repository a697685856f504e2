#!/bin/bash
# junit_file_name_bytes.sh -- a test file name with an invalid byte: the classname is valid UTF-8
# expect: exit 0
# stdout: "parsed 1"
# skip: python3
f=$'t\xff.lua'
printf 'local test = require "ehalab.test"\ntest.procedure("p", function(t) t:truth("R", "w", true) end)\n' > "$f"
"$EHALAB" --out out --junit out/j.xml test "$f" > /dev/null
rm -f "$f"
python3 -c 'import sys,xml.dom.minidom; d=xml.dom.minidom.parse(sys.argv[1]); print("parsed", len(d.getElementsByTagName("testcase")))' out/j.xml
