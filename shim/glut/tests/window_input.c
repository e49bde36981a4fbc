/* window_input: logs every GLUT callback it gets, one line each, for the
 * window back end's input test (shim/glut/tests/window_test.sh). Built like a
 * student's program. The window close makes glutMainLoop return (freeglut's
 * GLUT_ACTION_GLUTMAINLOOP_RETURNS), which the log records before exit. */
#include <GL/freeglut.h>
#include <stdio.h>

static void say(const char* what, int a, int b, int c, int d) {
    printf("%s %d %d %d %d\n", what, a, b, c, d);
    fflush(stdout);
}

static void display(void) {
    glClearColor(0.2f, 0.4f, 0.6f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glutSwapBuffers();
}

static void reshape(int w, int h) {
    glViewport(0, 0, w, h);
    say("reshape", w, h, 0, 0);
}

static void keyboard(unsigned char key, int x, int y) { say("key", key, glutGetModifiers(), x, y); }
static void keyboardUp(unsigned char key, int x, int y) { say("keyup", key, glutGetModifiers(), x, y); }
static void special(int key, int x, int y) { say("special", key, glutGetModifiers(), x, y); }
static void specialUp(int key, int x, int y) { say("specialup", key, glutGetModifiers(), x, y); }
static void mouse(int b, int s, int x, int y) { say("mouse", b, s, x, y); }
static void motion(int x, int y) { say("motion", x, y, 0, 0); }
static void passive(int x, int y) { say("passive", x, y, 0, 0); }
static void entry(int s) { say("entry", s, 0, 0, 0); }
static void closed(void) { say("close", glutGetWindow(), 0, 0, 0); }

int main(int argc, char** argv) {
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGBA);
    glutInitWindowSize(200, 150);
    glutCreateWindow("fixedgl-input");
    glutSetOption(GLUT_ACTION_ON_WINDOW_CLOSE, GLUT_ACTION_GLUTMAINLOOP_RETURNS);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutKeyboardUpFunc(keyboardUp);
    glutSpecialFunc(special);
    glutSpecialUpFunc(specialUp);
    glutMouseFunc(mouse);
    glutMotionFunc(motion);
    glutPassiveMotionFunc(passive);
    glutEntryFunc(entry);
    glutCloseFunc(closed);
    glutMainLoop();
    say("returned", 0, 0, 0, 0);
    return 0;
}
