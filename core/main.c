/* cellclutch command-line entry point. */
#include <stdio.h>

int main(void)
{
    fprintf(stderr, "cellclutch: not built yet\n");
    return 1;
}
