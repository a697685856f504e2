/*
** test_units.c -- the units parser: values of the quantities that appear in
** actuator data sheets, dimension checks, and the error messages.
** Expected values are exact SI definitions (1 rpm = 2 pi/60 rad/s,
** 1 L = 1e-3 m^3, 0 degC = 273.15 K).
*/
#include "tap.h"

#include "core/units.h"

#define PI 3.14159265358979323846

/* convert text with the expected dimension and compare, relative tolerance */
static void conv(const char *text, eha_dim d, double want)
{
	eha_err e = { "" };
	double v = NAN;
	char name[96];
	int rc = eha_units_convert(text, d, &v, &e);
	snprintf(name, sizeof name, "'%s'", text);
	if (rc != 0)
		tap_ok(0, "%s: %s", name, e.msg);
	else if (want == 0.0)
		tap_near(v, want, 1e-300, name);
	else
		tap_rel(v, want, 1e-12, name);
}

/* parse must fail and the message must contain frag */
static void bad(const char *text, const char *frag)
{
	eha_err e = { "" };
	eha_quantity q;
	char name[96];
	int rc = eha_units_parse(text, &q, &e);
	snprintf(name, sizeof name, "'%s' refused", text);
	tap_ok(rc == -1, "%s", name);
	tap_contains(e.msg, frag, name);
}

int main(void)
{
	eha_err e = { "" };
	eha_quantity q;
	double v;
	char buf[64];

	/* values from the brief's data sheets */
	conv("28 MPa", EHA_DIM_PRESSURE, 28e6);
	conv("9.94 cm3/rev", EHA_DIM_DISPLACEMENT, 9.94e-6 / (2 * PI));
	conv("188 rad/s", EHA_DIM_FREQ, 188.0);
	conv("1800 rpm", EHA_DIM_FREQ, 1800 * 2 * PI / 60);
	tap_near(1800 * 2 * PI / 60, 188.4956, 1e-4, "1800 rpm = 188.4956 rad/s");
	conv("100 L/min", EHA_DIM_FLOW, 100e-3 / 60);
	conv("23.72 cm2", EHA_DIM_AREA, 23.72e-4);
	conv("23.72 cm²", EHA_DIM_AREA, 23.72e-4);
	conv("2.5e-12 m^5/(N*s)", EHA_DIM_LEAK, 2.5e-12);
	conv("2.5e-12 m3/(s Pa)", EHA_DIM_LEAK, 2.5e-12);
	conv("37.5 mm", EHA_DIM_LENGTH, 0.0375);
	conv("5.33e-3 m2/s", EHA_DIM_FLOW_GAIN, 5.33e-3);
	conv("0.868 N*m/A", EHA_DIM_FLUX, 0.868);
	conv("0.868 V*s/rad", EHA_DIM_FLUX, 0.868);
	conv("2.9 mH", EHA_DIM_INDUCTANCE, 2.9e-3);
	conv("40 degC", EHA_DIM_TEMPERATURE, 313.15);
	conv("-10 °C", EHA_DIM_TEMPERATURE, 263.15);
	conv("1 bar", EHA_DIM_PRESSURE, 1e5);
	conv("20 kN", EHA_DIM_FORCE, 2e4);
	conv("3000 psi", EHA_DIM_PRESSURE, 3000 * 6894.757293168361);
	conv("1 lbf", EHA_DIM_FORCE, 4.4482216152605);
	conv("1 in", EHA_DIM_LENGTH, 0.0254);
	conv("2.1 mL/rev", EHA_DIM_DISPLACEMENT, 2.1e-6 / (2 * PI));
	conv("3 cc", EHA_DIM_VOLUME, 3e-6);
	conv("5 mm3", EHA_DIM_VOLUME, 5e-9);
	conv("12 rev/min", EHA_DIM_FREQ, 12 * 2 * PI / 60);
	conv("50 Hz", EHA_DIM_FREQ, 50.0);
	conv("1.5 kW", EHA_DIM_POWER, 1500.0);
	conv("2 kWh", EHA_DIM_ENERGY, 7.2e6);
	conv("12 Nm", EHA_DIM_TORQUE, 12.0);
	conv("12 N m", EHA_DIM_TORQUE, 12.0);
	conv("12 N·m", EHA_DIM_TORQUE, 12.0);
	conv("0.25 ohm", EHA_DIM_RESISTANCE, 0.25);
	conv("250 mΩ", EHA_DIM_RESISTANCE, 0.25);
	conv("270 V", EHA_DIM_VOLTAGE, 270.0);
	conv("30 mA", EHA_DIM_CURRENT, 0.03);
	conv("15 mWb", EHA_DIM_FLUX, 0.015);
	conv("850 kg/m3", EHA_DIM_DENSITY, 850.0);
	conv("0.85 g/cm3", EHA_DIM_DENSITY, 850.0);
	conv("10 cSt", EHA_DIM_VISCOSITY_KIN, 1e-5);
	conv("8.5 mPa*s", EHA_DIM_VISCOSITY_DYN, 8.5e-3);
	conv("8.5 cP", EHA_DIM_VISCOSITY_DYN, 8.5e-3);
	conv("1.2e-4 kg m^2", EHA_DIM_INERTIA, 1.2e-4);
	conv("1e-3 N*m*s", EHA_DIM_ROT_DAMPING, 1e-3);
	conv("2e7 N/m", EHA_DIM_STIFFNESS, 2e7);
	conv("1500 N s/m", EHA_DIM_DAMPING, 1500.0);
	conv("2 ms", EHA_DIM_TIME, 2e-3);
	conv("3 min", EHA_DIM_TIME, 180.0);
	conv("50 µs", EHA_DIM_TIME, 5e-5);
	conv("90 deg", EHA_DIM_NONE, PI / 2);
	conv("0.5 rev", EHA_DIM_NONE, PI);
	conv("50 %", EHA_DIM_NONE, 0.5);
	conv("2 s^-1", EHA_DIM_FREQ, 2.0);
	conv("2 s-1", EHA_DIM_FREQ, 2.0);
	conv("2 s⁻¹", EHA_DIM_FREQ, 2.0);
	conv("9.81 m/s2", EHA_DIM_ACCEL, 9.81);
	conv("  7.5e3   ", EHA_DIM_NONE, 7500.0);
	conv("-1.5 mm", EHA_DIM_LENGTH, -1.5e-3);

	/* has_hz */
	tap_ok(eha_units_parse("2 kHz", &q, &e) == 0 && q.has_hz == 1 && q.value == 2000.0, "has_hz set for kHz");
	tap_ok(eha_units_parse("2 rad/s", &q, &e) == 0 && q.has_hz == 0, "has_hz clear for rad/s");
	/* has_angle: a displacement without an angle is ambiguous (per rev or per rad?) */
	tap_ok(eha_units_parse("9.94 cm3/rev", &q, &e) == 0 && q.has_angle == 1, "has_angle set for cm3/rev");
	tap_ok(eha_units_parse("1800 rpm", &q, &e) == 0 && q.has_angle == 1 && q.has_hz == 0, "has_angle set for rpm");
	tap_ok(eha_units_parse("9.94 cm3", &q, &e) == 0 && q.has_angle == 0, "has_angle clear for cm3");
	tap_ok(eha_units_parse("50 Hz", &q, &e) == 0 && q.has_angle == 0, "has_angle clear for Hz");
	tap_ok(eha_units_parse("6 krpm", &q, &e) == 0 && fabs(q.value - 200 * 3.14159265358979) < 1e-9, "6 krpm = 200 pi rad/s");
	tap_ok(eha_units_parse("0.5 mJ", &q, &e) == 0 && fabs(q.value - 5e-4) < 1e-18, "0.5 mJ = 5e-4 J");
	tap_ok(eha_units_parse("1.5 T", &q, &e) == 0 && q.dim.kg == 1 && q.dim.A == -1 && q.value == 1.5, "tesla: kg s^-2 A^-1");
	tap_ok(eha_units_parse("28e6", &q, &e) == 0 && eha_dim_eq(q.dim, EHA_DIM_NONE) && q.value == 28e6,
	       "bare number is SI and dimensionless");

	/* formatting and names */
	eha_dim_format(EHA_DIM_PRESSURE, buf, sizeof buf);
	tap_ok(strcmp(buf, "Pa") == 0, "format pressure: %s", buf);
	eha_dim_format(EHA_DIM_LEAK, buf, sizeof buf);
	tap_ok(strcmp(buf, "m^3/(Pa s)") == 0, "format leak: %s", buf);
	{
		eha_dim odd = { 1, 1, -3, -1, 0 };
		eha_dim_format(odd, buf, sizeof buf);
		tap_ok(strcmp(buf, "kg m/(s^3 A)") == 0 && eha_dim_name(odd) == NULL,
		       "format unnamed: %s", buf);
		tap_ok(eha_units_parse("1 kg m/(s^3 A)", &q, &e) == 0 && eha_dim_eq(q.dim, odd),
		       "formatted base units parse back");
	}
	tap_ok(eha_dim_eq(EHA_DIM_TORQUE, EHA_DIM_ENERGY), "torque has the dimension of energy");
	tap_ok(eha_dim_name(EHA_DIM_LENGTH) != NULL && strcmp(eha_dim_name(EHA_DIM_LENGTH), "length") == 0,
	       "name of length");

	/* wrong dimension */
	tap_ok(eha_units_convert("5 m", EHA_DIM_PRESSURE, &v, &e) == -1, "length for pressure refused");
	tap_contains(e.msg, "'5 m' is a length (m), expected a pressure (Pa)", "dimension message");
	/* a bare number is SI (units.h), so it takes the expected dimension; a
	   dimensionless unit (%) does not */
	tap_ok(eha_units_convert("5", EHA_DIM_FORCE, &v, &e) == 0 && v == 5.0, "bare number for force is 5 N");
	tap_ok(eha_units_convert("5 %", EHA_DIM_FORCE, &v, &e) == -1, "a percentage for force refused");
	tap_contains(e.msg, "is dimensionless, expected a force (N)", "dimensionless message");

	/* errors */
	bad("28 Mpa", "did you mean 'MPa'?");
	bad("28 Mpa", "unknown unit 'Mpa'");
	bad("5 kpa", "did you mean 'kPa'?");
	bad("5 xyzzy", "unknown unit 'xyzzy'");
	bad("5 MPa!", "unexpected '!'");
	bad("5 m2s", "missing '*' or space");
	bad("nan", "must be a finite number");
	bad("inf MPa", "must be a finite number");
	bad("-1e999 Pa", "must be a finite number");
	bad("", "empty");
	bad("   ", "empty");
	bad("MPa", "does not start with a number");
	bad("5 m^", "missing exponent");
	bad("5 m^1000", "exponent too large");
	bad("5 m^90*m^90", "exponent overflow");
	bad("5 m/s/s", "more than one '/'");
	bad("5 m^5/(N*s", "missing ')'");
	bad("5 W/degC", "only as the whole unit");
	bad("5 hp", "ambiguous");
	bad("5 m *", "missing unit");
	bad("5 \xff\xfe", "unknown unit");
	bad("5 \xc2", "unknown unit");
	bad("5 m\xe2\x81", "unknown unit");
	tap_ok(eha_units_parse(NULL, &q, NULL) == -1, "NULL text refused, NULL err allowed");

	return tap_done();
}
