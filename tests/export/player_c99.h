/* The player as compiled for firmware (player_c99.c: C99, -pedantic, -Werror), for the replay tests. */
#ifndef TLDR_TESTS_EXPORT_PLAYER_C99_H
#define TLDR_TESTS_EXPORT_PLAYER_C99_H

#include "tldr_player.h"

tldr_player_status c99_player_init(tldr_player *p, const tldr_player_table *t);
tldr_player_status c99_player_step(const tldr_player *p, uint32_t t_us, tldr_player_output *out);

#endif
