/* Mathematical constants shared by every layer (C11 has no M_PI without feature macros). */
#ifndef TLDR_CORE_CONSTANTS_H
#define TLDR_CORE_CONSTANTS_H

#define TLDR_PI 3.14159265358979323846
#define TLDR_TWO_PI (2.0 * TLDR_PI)

#endif
