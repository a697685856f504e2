#!/bin/bash
# examples/yang2024_study.lua at reduced resolution ("quick"), as a user runs
# it: `ehalab run ... --out DIR` prints every table, every check passes, and
# DIR holds results.json with the keys issue 10 names and the report (the
# Markdown, a CSV per table, each figure as PNG and SVG drawn by gnuplot).
. "$(dirname "$0")/lib.sh"
cp "$TOP"/examples/*.lua "$T/"
cd "$T" || exit 1
run "$EHALAB" run yang2024_study.lua quick --out "$T/out"
is "$RC" 0 "the study exits 0${ERR:+ ($ERR)}"
unlike "$OUT" "FAIL " "no check fails"
unlike "$OUT" "ERROR " "no procedure raises"
for table in "EHA load spectra" "CVA load spectra" "EHA velocity steps" "CVA velocity steps" "EHA load holding" \
             "CVA load holding" "EHA mission" "CVA mission" "EHA sensitivity" "CVA sensitivity"; do
	like "$OUT" "$table" "prints the table: $table"
done
# results.json: the keys, each a finite number (perl's core JSON::PP reads it)
perl -MJSON::PP -e '
	local $/; open my $f, "<", $ARGV[0] or die "results.json: $!"; my $r = decode_json(<$f>);
	my @bad;
	my $num = sub { my ($v, $what) = @_; push @bad, $what unless defined $v && !ref $v && $v =~ /^-?[0-9.]+(e[-+]?[0-9]+)?$/i };
	for my $m (qw(cva eha)) {
		$num->($r->{load_spectrum}{$m}{$_}{efficiency_with_source_pct}, "load_spectrum.$m.$_.efficiency_with_source_pct") for qw(a b c d e);
		my $h = $r->{holding}{$m};
		push @bad, "holding.$m is not a list of 3" unless ref $h eq "ARRAY" && @$h == 3;
		for my $i (0 .. $#$h) { $num->($h->[$i]{$_}, "holding.$m\[$i].$_") for qw(force_kN loss_W) }
		$num->($r->{mission}{$m}{$_}, "mission.$m.$_") for qw(efficiency_pct efficiency_with_source_pct);
	}
	for my $p (qw(d_p1 l_p1 d_p2 l_p2 q_t p_s dp)) { $num->($r->{sensitivity}{cva}{$p}{$_}, "sensitivity.cva.$p.$_") for qw(mean std) }
	for my $p (qw(n_p dp D_p)) { $num->($r->{sensitivity}{eha}{$p}{$_}, "sensitivity.eha.$p.$_") for qw(mean std) }
	print join("\n", @bad), "\n" if @bad; exit(@bad ? 1 : 0);
' out/results.json
ok $? "results.json has every key of issue 10 item 8, each a number"
[ -s out/yang2024_study.md ]; ok $? "the report's Markdown is written"
n=$(ls out/yang2024_study-*.csv 2>/dev/null | wc -l)
[ "$n" -eq 11 ]; ok $? "a CSV per table: 11 ($n)"
for fig in eha-tracking-a cva-tracking-e eha-loss-shares cva-loss-shares holding eha-sensitivity cva-sensitivity \
           eha-mission-losses cva-mission-losses; do
	sig=$(head -c 8 "out/yang2024_study-$fig.png" 2>/dev/null | od -An -tx1 | tr -d ' \n')
	is "$sig" "89504e470d0a1a0a" "figure $fig is a PNG"
	grep -q '<svg' "out/yang2024_study-$fig.svg" 2>/dev/null; ok $? "figure $fig is an SVG"
done
like "$(cat out/yang2024_study.md)" "| a | 968." "the EHA's input at (a) is the calibrated 968 W"
ls out | grep -q '\.tmp' && bad=1 || bad=0
is "$bad" 0 "no temporary file is left"
done_testing
