/* aaline: antialiased lines. GL_LINE_SMOOTH gives each line fragment a
   coverage value in alpha; with blending (GL_SRC_ALPHA,
   GL_ONE_MINUS_SRC_ALPHA) the edges fade into the background instead of
   showing stairs. The hint GL_LINE_SMOOTH_HINT asks for GL_DONT_CARE
   quality. A fan of lines and a crossing pair: 'r' turns them, 'a' toggles
   the antialiasing, 'w' changes the line width. */
#include <stdlib.h>
#include <math.h>
#include <GL/glut.h>
#include <GL/glu.h>

static GLfloat angle = 0.0f;
static GLfloat width = 1.5f;
static int smooth = 1;

static void setSmoothing(void)
{
    if (smooth) {
        glEnable(GL_LINE_SMOOTH);
        glEnable(GL_BLEND);
        glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
        glHint(GL_LINE_SMOOTH_HINT, GL_DONT_CARE);
    } else {
        glDisable(GL_LINE_SMOOTH);
        glDisable(GL_BLEND);
    }
}

static void display(void)
{
    int i;
    glClear(GL_COLOR_BUFFER_BIT);
    glLineWidth(width);

    /* a fan of twelve lines in the left half */
    glPushMatrix();
    glTranslatef(-0.5f, 0.0f, 0.0f);
    glRotatef(angle, 0.0f, 0.0f, 1.0f);
    glBegin(GL_LINES);
    for (i = 0; i < 12; i++) {
        double a = i * 3.14159265358979 / 12.0;
        glColor3f(1.0f, (GLfloat)i / 12.0f, 0.3f);
        glVertex2f(0.0f, 0.0f);
        glVertex2f((GLfloat)(0.45 * cos(a)), (GLfloat)(0.45 * sin(a)));
    }
    glEnd();
    glPopMatrix();

    /* a green and a blue line crossing in the right half */
    glPushMatrix();
    glTranslatef(0.5f, 0.0f, 0.0f);
    glRotatef(-angle, 0.0f, 0.0f, 1.0f);
    glColor3f(0.0f, 1.0f, 0.0f);
    glBegin(GL_LINES);
    glVertex2f(-0.4f, 0.4f);
    glVertex2f(0.4f, -0.4f);
    glEnd();
    glColor3f(0.0f, 0.0f, 1.0f);
    glBegin(GL_LINES);
    glVertex2f(0.4f, 0.4f);
    glVertex2f(-0.4f, -0.4f);
    glEnd();
    glPopMatrix();
    glFlush();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    if (w <= h)
        gluOrtho2D(-1.0, 1.0, -1.0 * h / w, 1.0 * h / w);
    else
        gluOrtho2D(-1.0 * w / h, 1.0 * w / h, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

static void keyboard(unsigned char key, int x, int y)
{
    (void)x;
    (void)y;
    switch (key) {
    case 'r': angle += 20.0f; break;
    case 'a': smooth = !smooth; setSmoothing(); break;
    case 'w': width = width < 3.0f ? width + 1.0f : 1.0f; break;
    case 27: exit(0);
    default: return;
    }
    glutPostRedisplay();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
    glutInitWindowSize(320, 180);
    glutCreateWindow("aaline");
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    setSmoothing();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutMainLoop();
    return 0;
}
