/* stencil: a diamond is drawn into the stencil buffer only (colour writes
   off); then a lit teapot is drawn where the stencil is 1 (inside the
   diamond) and a ring of lit cubes where it is not. 'x' and 'y' turn the
   scene, 'i' swaps what is inside and outside; a reshape redraws the mask. */
#include <stdlib.h>
#include <GL/glut.h>
#include <GL/glu.h>

static GLfloat spinX = 20.0f, spinY = 0.0f;
static int swapInside = 0;

static void init(void)
{
    GLfloat pos[] = { 1.0f, 1.0f, 1.0f, 0.0f };
    GLfloat spec[] = { 0.8f, 0.8f, 0.8f, 1.0f };
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT, GL_SHININESS, 32.0f);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glClearColor(0.0f, 0.0f, 0.2f, 0.0f);
    glClearStencil(0);
}

static void material(GLfloat r, GLfloat g, GLfloat b)
{
    GLfloat c[4];
    c[0] = r;
    c[1] = g;
    c[2] = b;
    c[3] = 1.0f;
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, c);
}

static void teapot(void)
{
    material(0.9f, 0.7f, 0.2f);
    glutSolidTeapot(0.9);
}

static void cubes(void)
{
    int i;
    material(0.3f, 0.7f, 0.9f);
    for (i = 0; i < 8; ++i) {
        glPushMatrix();
        glRotatef(45.0f * (GLfloat)i, 0.0f, 0.0f, 1.0f);
        glTranslatef(1.6f, 0.0f, 0.0f);
        glRotatef(30.0f, 1.0f, 1.0f, 0.0f);
        glutSolidCube(0.5);
        glPopMatrix();
    }
}

/* the stencil mask: a diamond in front of everything, stencil value 1 */
static void drawMask(void)
{
    glClear(GL_STENCIL_BUFFER_BIT);
    glStencilFunc(GL_ALWAYS, 1, 1);
    glStencilOp(GL_REPLACE, GL_REPLACE, GL_REPLACE);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_LIGHTING);
    glMatrixMode(GL_PROJECTION);
    glPushMatrix();
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glPushMatrix();
    glLoadIdentity();
    glBegin(GL_QUADS);
    glVertex2f(-0.6f, 0.0f);
    glVertex2f(0.0f, -0.6f);
    glVertex2f(0.6f, 0.0f);
    glVertex2f(0.0f, 0.6f);
    glEnd();
    glPopMatrix();
    glMatrixMode(GL_PROJECTION);
    glPopMatrix();
    glMatrixMode(GL_MODELVIEW);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
}

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_STENCIL_TEST);
    drawMask();

    glPushMatrix();
    glRotatef(spinX, 1.0f, 0.0f, 0.0f);
    glRotatef(spinY, 0.0f, 1.0f, 0.0f);

    glStencilFunc(GL_EQUAL, 1, 1);       /* inside the diamond */
    if (swapInside) cubes();
    else teapot();

    glStencilFunc(GL_NOTEQUAL, 1, 1);    /* outside */
    if (swapInside) teapot();
    else cubes();

    glPopMatrix();
    glDisable(GL_STENCIL_TEST);
    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, (double)w / (double)h, 3.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -6.0f);
}

static void keyboard(unsigned char key, int x, int y)
{
    (void)x;
    (void)y;
    switch (key) {
    case 'x': spinX += 15.0f; break;
    case 'y': spinY += 20.0f; break;
    case 'i': swapInside = !swapInside; break;
    case 27: exit(0);
    default: return;
    }
    glutPostRedisplay();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH | GLUT_STENCIL);
    glutInitWindowSize(300, 300);
    glutCreateWindow("stencil");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutMainLoop();
    return 0;
}
