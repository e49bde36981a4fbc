/* alpha: two overlapping triangles, yellow and cyan, each with alpha 0.75,
   blended with GL_SRC_ALPHA / GL_ONE_MINUS_SRC_ALPHA. The colour of the
   overlap depends on which one is drawn first: 't' swaps the order, 'b'
   turns blending off and on. Single-buffered, as many course programs are. */
#include <stdlib.h>
#include <GL/glut.h>
#include <GL/glu.h>

static int yellowFirst = 1;

static void yellowTriangle(void)
{
    glBegin(GL_TRIANGLES);
    glColor4f(1.0f, 1.0f, 0.0f, 0.75f);
    glVertex2f(0.1f, 0.9f);
    glVertex2f(0.1f, 0.1f);
    glVertex2f(0.7f, 0.5f);
    glEnd();
}

static void cyanTriangle(void)
{
    glBegin(GL_TRIANGLES);
    glColor4f(0.0f, 1.0f, 1.0f, 0.75f);
    glVertex2f(0.9f, 0.9f);
    glVertex2f(0.3f, 0.5f);
    glVertex2f(0.9f, 0.1f);
    glEnd();
}

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT);
    if (yellowFirst) {
        yellowTriangle();
        cyanTriangle();
    } else {
        cyanTriangle();
        yellowTriangle();
    }
    glFlush();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    if (w <= h)
        gluOrtho2D(0.0, 1.0, 0.0, (double)h / (double)w);
    else
        gluOrtho2D(0.0, (double)w / (double)h, 0.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

static void keyboard(unsigned char key, int x, int y)
{
    (void)x;
    (void)y;
    switch (key) {
    case 't': yellowFirst = !yellowFirst; break;
    case 'b':
        if (glIsEnabled(GL_BLEND)) glDisable(GL_BLEND);
        else glEnable(GL_BLEND);
        break;
    case 27: exit(0);
    default: return;
    }
    glutPostRedisplay();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
    glutInitWindowSize(200, 200);
    glutCreateWindow("alpha");
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glShadeModel(GL_FLAT);
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutMainLoop();
    return 0;
}
