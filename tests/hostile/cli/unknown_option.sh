#!/bin/bash
# unknown_option.sh -- an unknown option is named
# expect: exit 2
# stderr: "unknown option '--bogus'"
"$EHALAB" --bogus run x.lua
