/* crash: a GLUT program that dies of SIGSEGV right after creating its window,
   for fixedgl-run's and fixedgl-compare's crash reports. */
#include <GL/glut.h>
#include <signal.h>

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
    glutInitWindowSize(64, 64);
    glutCreateWindow("crash");
    /* The default action, so a sanitizer's SIGSEGV handler (the ASan build)
       cannot turn the signal into an abort. */
    signal(SIGSEGV, SIG_DFL);
    raise(SIGSEGV);
    return 0;
}
