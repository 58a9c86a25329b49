/*
** zap's exit codes, shared by the whole program (README, "Exit status"; zap.1).
*/
#ifndef ZAP_EXIT_H
#define ZAP_EXIT_H

enum { ZAP_OK = 0, ZAP_EINPUT = 1, ZAP_EUSAGE = 2, ZAP_EIO = 3 };

#endif
