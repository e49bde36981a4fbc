/* bezsurf: a bicubic Bezier patch from a 4x4 grid of control points with a
   two-dimensional evaluator (glMap2f), drawn as a wire mesh of iso-lines
   with glEvalCoord2f; the control points are drawn as red points.
   'x' / 'y' turn the patch, 'n' doubles the number of iso-lines. */
#include <stdlib.h>
#include <GL/glut.h>
#include <GL/glu.h>

static GLfloat ctrl[4][4][3];
static GLfloat rotX = -60.0f, rotZ = 20.0f;
static int lines = 8;

/* a wave: the middle control points up, the corners down */
static void makeControlPoints(void)
{
    int u, v;
    for (u = 0; u < 4; u++) {
        for (v = 0; v < 4; v++) {
            ctrl[u][v][0] = 2.0f * ((GLfloat)u - 1.5f);
            ctrl[u][v][1] = 2.0f * ((GLfloat)v - 1.5f);
            ctrl[u][v][2] = ((u == 1 || u == 2) && (v == 1 || v == 2)) ? 3.0f : -1.5f;
        }
    }
    ctrl[0][3][2] = 2.0f;   /* and one corner pulled up */
}

static void display(void)
{
    int i, j, u, v;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glPushMatrix();
    glRotatef(rotX, 1.0f, 0.0f, 0.0f);
    glRotatef(rotZ, 0.0f, 0.0f, 1.0f);

    glColor3f(0.6f, 1.0f, 0.6f);
    for (j = 0; j <= lines; j++) {
        glBegin(GL_LINE_STRIP);
        for (i = 0; i <= 30; i++)
            glEvalCoord2f((GLfloat)i / 30.0f, (GLfloat)j / (GLfloat)lines);
        glEnd();
        glBegin(GL_LINE_STRIP);
        for (i = 0; i <= 30; i++)
            glEvalCoord2f((GLfloat)j / (GLfloat)lines, (GLfloat)i / 30.0f);
        glEnd();
    }

    glPointSize(4.0f);
    glColor3f(1.0f, 0.2f, 0.2f);
    glBegin(GL_POINTS);
    for (u = 0; u < 4; u++)
        for (v = 0; v < 4; v++) glVertex3fv(ctrl[u][v]);
    glEnd();
    glPopMatrix();
    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    if (w <= h)
        glOrtho(-5.5, 5.5, -5.5 * h / w, 5.5 * h / w, -10.0, 10.0);
    else
        glOrtho(-5.5 * w / h, 5.5 * w / h, -5.5, 5.5, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

static void keyboard(unsigned char key, int x, int y)
{
    (void)x;
    (void)y;
    switch (key) {
    case 'x': rotX += 20.0f; break;
    case 'y': rotZ += 30.0f; break;
    case 'n': lines *= 2; break;
    case 27: exit(0);
    default: return;
    }
    glutPostRedisplay();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(280, 280);
    glutCreateWindow("bezsurf");
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    makeControlPoints();
    glMap2f(GL_MAP2_VERTEX_3, 0.0f, 1.0f, 3, 4, 0.0f, 1.0f, 12, 4, &ctrl[0][0][0]);
    glEnable(GL_MAP2_VERTEX_3);
    glEnable(GL_DEPTH_TEST);
    glShadeModel(GL_FLAT);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutMainLoop();
    return 0;
}
