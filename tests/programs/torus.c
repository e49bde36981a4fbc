/* torus: a flat-shaded torus (quad strips, coloured by position instead of
   lit) built once into a display list from its parametric equation, then
   drawn with glCallList. 'x', 'y'
   rotate it about those axes, 'i' resets; 'w' rebuilds the list with a
   coarser mesh and as lines (the list is deleted and compiled again). */
#include <stdlib.h>
#include <math.h>
#include <GL/glut.h>
#include <GL/glu.h>

static GLuint torusList;
static int wire = 0;

/* numc sides around the tube, numt segments around the ring */
static void buildTorus(int numc, int numt)
{
    const double twoPi = 2.0 * 3.14159265358979323846;
    int i, j, k;
    for (i = 0; i < numc; i++) {
        glBegin(wire ? GL_LINE_STRIP : GL_QUAD_STRIP);
        for (j = 0; j <= numt; j++) {
            for (k = 1; k >= 0; k--) {
                double s = (i + k) % numc + 0.5;
                double t = j % numt;
                double x = (1.0 + 0.2 * cos(s * twoPi / numc)) * cos(t * twoPi / numt);
                double y = (1.0 + 0.2 * cos(s * twoPi / numc)) * sin(t * twoPi / numt);
                double z = 0.2 * sin(s * twoPi / numc);
                /* colour by position on the tube: a simple shading substitute */
                glColor3f((GLfloat)(0.5 + 0.5 * cos(s * twoPi / numc)),
                          (GLfloat)(0.3 + 0.3 * sin(t * twoPi / numt)), 0.6f);
                glVertex3f((GLfloat)x, (GLfloat)y, (GLfloat)z);
            }
        }
        glEnd();
    }
}

static void makeList(void)
{
    if (torusList) glDeleteLists(torusList, 1);
    torusList = glGenLists(1);
    glNewList(torusList, GL_COMPILE);
    if (wire) buildTorus(8, 16);
    else buildTorus(8, 25);
    glEndList();
}

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glCallList(torusList);
    glFlush();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(30.0, (double)w / (double)h, 1.0, 100.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 0.0, 7.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
}

static void keyboard(unsigned char key, int x, int y)
{
    (void)x;
    (void)y;
    switch (key) {
    case 'x': glRotatef(30.0f, 1.0f, 0.0f, 0.0f); break;
    case 'y': glRotatef(30.0f, 0.0f, 1.0f, 0.0f); break;
    case 'i':
        glLoadIdentity();
        gluLookAt(0.0, 0.0, 7.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
        break;
    case 'w': wire = !wire; makeList(); break;
    case 27: exit(0);
    default: return;
    }
    glutPostRedisplay();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(240, 240);
    glutCreateWindow("torus");
    glShadeModel(GL_FLAT);
    glEnable(GL_DEPTH_TEST);
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    makeList();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutMainLoop();
    return 0;
}
