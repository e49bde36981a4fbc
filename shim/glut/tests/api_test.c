/* GLUT semantics of the headless back end, checked from a C program built
   like a student's (GL + glut). Run with FIXEDGL_GLUT_EVENTS=api_test.events,
   FIXEDGL_GLUT_FRAMES=8 and FIXEDGL_GLUT_SCREEN=640x480. */
#include <GL/freeglut.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int passed, failed;
#define CHECK(cond)                                                              \
    do {                                                                         \
        if (cond) ++passed;                                                      \
        else { ++failed; fprintf(stderr, "api_test:%d: FAILED: %s\n", __LINE__, #cond); } \
    } while (0)

static int frame = -1;         /* display calls so far - 1 */
static int reshapes, lastW, lastH, visibleSeen, idleCalls, displayBeforeReshape;
static int timerOrder[8], timers;
static int keys[8], keyMods[8], nkeys;
static int menuValue = -1, menuStatusCalls;
static int mouseEvents, passiveEvents, motionEvents, specialKey = -1;

static void display(void)
{
    ++frame;
    if (reshapes == 0) displayBeforeReshape = 1;
    CHECK(glutGet(GLUT_ELAPSED_TIME) == frame * 16 || frame >= 5);
    glClear(GL_COLOR_BUFFER_BIT);
    glutSwapBuffers();
    glutPostRedisplay();
}

static void reshape(int w, int h)
{
    ++reshapes;
    lastW = w;
    lastH = h;
    glViewport(0, 0, w, h);
}

static void visibility(int v) { if (v == GLUT_VISIBLE) visibleSeen = 1; }
static void idle(void) { ++idleCalls; }

static void timer(int v)
{
    if (timers < 8) timerOrder[timers++] = v;
    if (v == 3) CHECK(glutGet(GLUT_ELAPSED_TIME) == 32);
}

static void keyboard(unsigned char k, int x, int y)
{
    (void)x;
    (void)y;
    if (nkeys < 8) {
        keys[nkeys] = k;
        keyMods[nkeys] = glutGetModifiers();
        ++nkeys;
    }
    if (k == 'r') glutReshapeWindow(200, 100);
    if (k == 'f') glutFullScreen();
    if (k == 'q') glutLeaveMainLoop();
}

static void special(int k, int x, int y)
{
    specialKey = k;
    CHECK(x == 11 && y == 12);
}

static void mouse(int b, int s, int x, int y)
{
    (void)x;
    (void)y;
    if (b == GLUT_LEFT_BUTTON) ++mouseEvents;
    (void)s;
}

static void motion(int x, int y) { (void)x; (void)y; ++motionEvents; }
static void passive(int x, int y) { (void)x; (void)y; ++passiveEvents; }
static void menu(int v) { menuValue = v; }
static void menuStatus(int status, int x, int y) { (void)status; (void)x; (void)y; ++menuStatusCalls; }

int main(int argc, char **argv)
{
    int sub, top;
    glutInit(&argc, argv);
    CHECK(glutGet(GLUT_INIT_STATE) == 1);
    CHECK(glutGet(GLUT_ELAPSED_TIME) == 0);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGBA | GLUT_DEPTH | GLUT_STENCIL);
    glutInitWindowSize(120, 90);
    CHECK(glutCreateWindow("api") == 1);
    CHECK(glutGetWindow() == 1);
    CHECK(glutGet(GLUT_WINDOW_WIDTH) == 120 && glutGet(GLUT_WINDOW_HEIGHT) == 90);
    CHECK(glutGet(GLUT_WINDOW_DEPTH_SIZE) == 24);
    CHECK(glutGet(GLUT_WINDOW_STENCIL_SIZE) == 8);
    CHECK(glutGet(GLUT_WINDOW_RED_SIZE) == 8);
    CHECK(glutGet(GLUT_WINDOW_DOUBLEBUFFER) == 1);
    CHECK(glutGet(GLUT_SCREEN_WIDTH) == 640 && glutGet(GLUT_SCREEN_HEIGHT) == 480);
    CHECK(glutDeviceGet(GLUT_HAS_KEYBOARD) == 1 && glutDeviceGet(GLUT_NUM_MOUSE_BUTTONS) == 3);
    CHECK(glutLayerGet(GLUT_OVERLAY_POSSIBLE) == 0);

    /* fonts */
    CHECK(GLUT_BITMAP_9_BY_15 == (void *)&glutBitmap9By15);
    CHECK(glutBitmapWidth(GLUT_BITMAP_9_BY_15, 'a') == 9);
    CHECK(glutBitmapWidth((void *)0x0002, 'a') == 9); /* Windows-style handle */
    CHECK(glutBitmapHeight(GLUT_BITMAP_9_BY_15) == 15 && glutBitmapHeight(GLUT_BITMAP_8_BY_13) == 13);
    CHECK(glutBitmapLength(GLUT_BITMAP_8_BY_13, (const unsigned char *)"abc\nab") == 24);
    CHECK(glutBitmapWidth(GLUT_BITMAP_TIMES_ROMAN_24, 'W') > glutBitmapWidth(GLUT_BITMAP_TIMES_ROMAN_24, 'i'));
    CHECK(fabs(glutStrokeHeight(GLUT_STROKE_ROMAN) - 152.381f) < 0.01f);
    CHECK(glutStrokeWidth(GLUT_STROKE_MONO_ROMAN, 'i') == 105 && glutStrokeWidth(GLUT_STROKE_MONO_ROMAN, 'W') == 105);
    CHECK(glutStrokeWidth(GLUT_STROKE_ROMAN, 'i') < glutStrokeWidth(GLUT_STROKE_ROMAN, 'W'));
    CHECK(glutStrokeLength(GLUT_STROKE_MONO_ROMAN, (const unsigned char *)"ab\nabc") == 314);

    /* menus: entry 2 of the right-button menu is a sub-menu */
    sub = glutCreateMenu(menu);
    glutAddMenuEntry("sub one", 21);
    glutAddMenuEntry("sub two", 22);
    top = glutCreateMenu(menu);
    glutAddMenuEntry("one", 1);
    glutAddSubMenu("more", sub);
    glutAddMenuEntry("three", 3);
    CHECK(glutGet(GLUT_MENU_NUM_ITEMS) == 3);
    glutChangeToMenuEntry(3, "THREE", 33);
    glutRemoveMenuItem(1);
    CHECK(glutGet(GLUT_MENU_NUM_ITEMS) == 2);
    glutAttachMenu(GLUT_RIGHT_BUTTON);
    CHECK(glutGetMenu() == top);
    glutMenuStatusFunc(menuStatus);

    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutVisibilityFunc(visibility);
    glutIdleFunc(idle);
    glutKeyboardFunc(keyboard);
    glutSpecialFunc(special);
    glutMouseFunc(mouse);
    glutMotionFunc(motion);
    glutPassiveMotionFunc(passive);
    glutTimerFunc(32, timer, 3);
    glutTimerFunc(0, timer, 1);
    glutTimerFunc(0, timer, 2);
    glutSetOption(GLUT_ACTION_ON_WINDOW_CLOSE, GLUT_ACTION_GLUTMAINLOOP_RETURNS);
    glutMainLoop(); /* returns at 'q' (frame 6) */

    CHECK(!displayBeforeReshape);
    CHECK(visibleSeen);
    CHECK(frame == 6);
    CHECK(idleCalls == 7); /* idle runs after display in each frame, also in the one that left the loop */
    CHECK(timers == 3 && timerOrder[0] == 1 && timerOrder[1] == 2 && timerOrder[2] == 3);
    CHECK(nkeys == 6);
    CHECK(keys[0] == 'a' && keyMods[0] == 0);
    CHECK(keys[1] == 'A' && keyMods[1] == GLUT_ACTIVE_SHIFT);
    CHECK(keys[2] == 3 && keyMods[2] == GLUT_ACTIVE_CTRL); /* ctrl+c */
    CHECK(specialKey == GLUT_KEY_PAGE_UP);
    CHECK(mouseEvents == 2);   /* click left: down + up; the right button has the menu */
    CHECK(motionEvents == 1 && passiveEvents == 1);
    CHECK(menuValue == 22 && menuStatusCalls == 2);
    CHECK(reshapes == 3 && lastW == 640 && lastH == 480); /* initial, 'r' -> 200x100, 'f' -> screen */
    printf("api_test: %d passed, %d failed\n", passed, failed);
    return failed ? 1 : 0;
}
