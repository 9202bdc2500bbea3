/* A translation unit of its own, compiled with -std=c99 -Wall -Wextra -Werror -pedantic (meson.build): the
 * replay tests run the player exactly as firmware builds it. */
#include "player_c99.h"

tldr_player_status c99_player_init(tldr_player *p, const tldr_player_table *t)
{
    return tldr_player_init(p, t);
}

tldr_player_status c99_player_step(const tldr_player *p, uint32_t t_us, tldr_player_output *out)
{
    return tldr_player_step(p, t_us, out);
}
