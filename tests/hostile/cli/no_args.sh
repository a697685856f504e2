#!/bin/bash
# no_args.sh -- ehalab with no command and no terminal: usage on stderr, exit 2
# expect: exit 2
# stderr: "usage: ehalab"
"$EHALAB" < /dev/null
