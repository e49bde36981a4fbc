/* subwindows: a main window with two sub-windows, each with its own context
   and callbacks; the right one spins a wire icosahedron from a timer. */
#include <GL/glut.h>
#include <GL/glu.h>

static int mainWin, leftWin, rightWin;
static float spin = 0.0f;

static void mainDisplay(void)
{
    glClearColor(0.25f, 0.25f, 0.25f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glutSwapBuffers();
}

static void leftDisplay(void)
{
    glClearColor(0.1f, 0.2f, 0.5f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 1.0f, 0.0f);
    glVertex2f(-0.8f, -0.8f);
    glColor3f(0.0f, 1.0f, 1.0f);
    glVertex2f(0.8f, -0.8f);
    glColor3f(1.0f, 0.0f, 1.0f);
    glVertex2f(0.0f, 0.8f);
    glEnd();
    glutSwapBuffers();
}

static void rightDisplay(void)
{
    glClearColor(0.3f, 0.05f, 0.05f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glLoadIdentity();
    glRotatef(spin, 0.3f, 1.0f, 0.0f);
    glColor3f(1.0f, 1.0f, 1.0f);
    glutWireIcosahedron();
    glutSwapBuffers();
}

static void rightReshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.2, 1.2, -1.2 * h / w, 1.2 * h / w, -2.0, 2.0);
    glMatrixMode(GL_MODELVIEW);
}

static void tick(int value)
{
    spin += 12.0f;
    glutPostWindowRedisplay(rightWin);
    glutTimerFunc(16, tick, value);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
    glutInitWindowSize(400, 220);
    mainWin = glutCreateWindow("subwindows");
    glutDisplayFunc(mainDisplay);
    leftWin = glutCreateSubWindow(mainWin, 10, 10, 185, 200);
    glutDisplayFunc(leftDisplay);
    rightWin = glutCreateSubWindow(mainWin, 205, 10, 185, 200);
    glutDisplayFunc(rightDisplay);
    glutReshapeFunc(rightReshape);
    glutTimerFunc(16, tick, 0);
    glutMainLoop();
    return 0;
}
