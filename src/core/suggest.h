/*
** suggest.h -- "did you mean": the edit distance and the one closeness rule
** every message of ehalab uses (parameters, options, components, channels,
** methods).  Unit symbols, short and many, keep a tighter rule of their own
** (units.c) on the same distance.
*/
#ifndef EHA_SUGGEST_H
#define EHA_SUGGEST_H

/* Levenshtein distance; strings of 64 characters or more count as 64 apart */
int eha_edit_distance(const char *a, const char *b);

/*
** "Did you mean": the one rule every message uses.  Offer the candidate
** nearest to key (edit distance) when at most a third of key is wrong (two
** edits for a key under six characters); otherwise none.
**     eha_suggest s;  eha_suggest_init(&s, key);
**     for (...) eha_suggest_add(&s, candidate);
**     const char *best = eha_suggest_best(&s);    // NULL: nothing close
** key may be NULL (a non-string key): nothing is ever offered.  The best
** candidate is copied (a channel name in a reused buffer may be one).
*/
typedef struct eha_suggest {
	const char *key;
	char best[64];
	int dist;
} eha_suggest;
void eha_suggest_init(eha_suggest *s, const char *key);
void eha_suggest_add(eha_suggest *s, const char *candidate);
const char *eha_suggest_best(const eha_suggest *s);

#endif
