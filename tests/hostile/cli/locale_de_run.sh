#!/bin/bash
# locale_de_run.sh -- ehalab run under a German locale: numbers still read with a dot
# expect: exit 0
# stdout: "v 0.0025"
# present: s.lua
printf "local eha = require \"ehalab\"\nprint(\"v\", eha.units.si(\"2.5 mm\", \"m\"))\n" > s.lua
LC_ALL=de_DE.UTF-8 LANG=de_DE.UTF-8 "$EHALAB" run s.lua
