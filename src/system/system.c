/*
** system.c -- what all architectures share.
*/
#include "system/system.h"

const char *eha_pw_kind_name(eha_pw_kind k)
{
	switch (k) {
	case EHA_PW_INPUT: return "input";
	case EHA_PW_OUTPUT: return "output";
	case EHA_PW_LOSS: return "loss";
	case EHA_PW_STORED: return "stored";
	}
	return "?";
}
