/*
** suggest.c -- "did you mean" (see suggest.h).
*/
#include "core/suggest.h"

#include <string.h>

int eha_edit_distance(const char *a, const char *b)
{
	enum { MAXL = 64 };
	int la = (int)strlen(a), lb = (int)strlen(b);
	if (la >= MAXL || lb >= MAXL)
		return MAXL;
	int prev[MAXL + 1], cur[MAXL + 1];
	for (int j = 0; j <= lb; j++)
		prev[j] = j;
	for (int i = 1; i <= la; i++) {
		cur[0] = i;
		for (int j = 1; j <= lb; j++) {
			int cost = a[i - 1] == b[j - 1] ? 0 : 1;
			int v = prev[j - 1] + cost;
			if (prev[j] + 1 < v) v = prev[j] + 1;
			if (cur[j - 1] + 1 < v) v = cur[j - 1] + 1;
			cur[j] = v;
		}
		memcpy(prev, cur, sizeof(int) * (size_t)(lb + 1));
	}
	return prev[lb];
}

void eha_suggest_init(eha_suggest *s, const char *key)
{
	s->key = key;
	s->best[0] = '\0';
	s->dist = 1 << 20;
}

void eha_suggest_add(eha_suggest *s, const char *candidate)
{
	size_t n = candidate ? strlen(candidate) : 0;
	if (s->key == NULL || n == 0 || n >= sizeof s->best)
		return;
	int d = eha_edit_distance(s->key, candidate);
	if (d < s->dist) {
		s->dist = d;
		memcpy(s->best, candidate, n + 1);
	}
}

const char *eha_suggest_best(const eha_suggest *s)
{
	if (s->key == NULL || s->best[0] == '\0')
		return NULL;
	/* close enough to be a typo: at most a third of the name wrong */
	int len = (int)strlen(s->key);
	return s->dist <= (len < 6 ? 2 : len / 3 + 1) ? s->best : NULL;
}
