/* bezcurve: a cubic Bezier curve from four control points with a
   one-dimensional evaluator (glMap1f + glEvalCoord1f in a line strip); the
   control points are drawn as yellow points joined by a grey polygon.
   '+' / '-' change the number of line segments, 'p' lifts the second
   control point, 'g' draws the curve with glMapGrid1f + glEvalMesh1. */
#include <stdlib.h>
#include <GL/glut.h>
#include <GL/glu.h>

static GLfloat ctrl[4][3] = {
    { -4.0f, -4.0f, 0.0f }, { -2.0f, 4.0f, 0.0f },
    { 2.0f, -4.0f, 0.0f }, { 4.0f, 4.0f, 0.0f }
};
static int segments = 30;
static int useGrid = 0;

static void loadMap(void)
{
    glMap1f(GL_MAP1_VERTEX_3, 0.0f, 1.0f, 3, 4, &ctrl[0][0]);
}

static void display(void)
{
    int i;
    glClear(GL_COLOR_BUFFER_BIT);

    /* the control polygon and points */
    glColor3f(0.4f, 0.4f, 0.4f);
    glBegin(GL_LINE_STRIP);
    for (i = 0; i < 4; i++) glVertex3fv(ctrl[i]);
    glEnd();
    glPointSize(5.0f);
    glColor3f(1.0f, 1.0f, 0.0f);
    glBegin(GL_POINTS);
    for (i = 0; i < 4; i++) glVertex3fv(ctrl[i]);
    glEnd();

    /* the curve */
    glColor3f(1.0f, 1.0f, 1.0f);
    if (useGrid) {
        glMapGrid1f(segments, 0.0f, 1.0f);
        glEvalMesh1(GL_LINE, 0, segments);
    } else {
        glBegin(GL_LINE_STRIP);
        for (i = 0; i <= segments; i++) glEvalCoord1f((GLfloat)i / (GLfloat)segments);
        glEnd();
    }
    glFlush();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    if (w <= h)
        glOrtho(-5.0, 5.0, -5.0 * h / w, 5.0 * h / w, -5.0, 5.0);
    else
        glOrtho(-5.0 * w / h, 5.0 * w / h, -5.0, 5.0, -5.0, 5.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

static void keyboard(unsigned char key, int x, int y)
{
    (void)x;
    (void)y;
    switch (key) {
    case '+': segments *= 2; break;
    case '-': if (segments > 2) segments /= 2; break;
    case 'p': ctrl[1][1] += 1.0f; loadMap(); break;
    case 'g': useGrid = !useGrid; break;
    case 27: exit(0);
    default: return;
    }
    glutPostRedisplay();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
    glutInitWindowSize(260, 260);
    glutCreateWindow("bezcurve");
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glShadeModel(GL_FLAT);
    loadMap();
    glEnable(GL_MAP1_VERTEX_3);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutMainLoop();
    return 0;
}
