/* spin_cube: a colour cube spinning in the idle callback, double-buffered with depth. */
#include <GL/glut.h>
#include <GL/glu.h>

static GLfloat angle = 0.0f;

static const GLfloat corner[8][3] = {
    {-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
    {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
static const int face[6][4] = {
    {0, 3, 2, 1}, {2, 3, 7, 6}, {0, 4, 7, 3}, {1, 2, 6, 5}, {4, 5, 6, 7}, {0, 1, 5, 4}};

static void colourCube(void)
{
    int f, k;
    glBegin(GL_QUADS);
    for (f = 0; f < 6; ++f)
        for (k = 0; k < 4; ++k) {
            const GLfloat *p = corner[face[f][k]];
            glColor3f((p[0] + 1) / 2, (p[1] + 1) / 2, (p[2] + 1) / 2);
            glVertex3fv(p);
        }
    glEnd();
}

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    gluLookAt(0.0, 0.0, 6.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
    glRotatef(angle, 1.0f, 1.0f, 0.0f);
    glRotatef(angle * 0.5f, 0.0f, 0.0f, 1.0f);
    colourCube();
    glutSwapBuffers();
}

static void idle(void)
{
    angle += 3.0f;
    if (angle > 360.0f) angle -= 360.0f;
    glutPostRedisplay();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, (double)w / (double)(h ? h : 1), 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(300, 300);
    glutCreateWindow("spin_cube");
    glEnable(GL_DEPTH_TEST);
    glClearColor(0.1f, 0.1f, 0.2f, 1.0f);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutIdleFunc(idle);
    glutMainLoop();
    return 0;
}
