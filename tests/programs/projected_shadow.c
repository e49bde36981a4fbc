/* projected_shadow: a coloured cube floating over a floor, with its shadow
   made by projecting the cube onto the plane y = 0 from a point light: the
   projection matrix is applied with glMultMatrixf, the shadow drawn in dark
   grey without lighting, then the lit cube on top. The light circles the
   cube with the (virtual) elapsed time. */
#include <math.h>
#include <GL/glut.h>
#include <GL/glu.h>

static GLfloat light[3] = {0.0f, 6.0f, 0.0f};

static const GLfloat corners[8][3] = {
    {-0.5f, 1.0f, -0.5f}, {0.5f, 1.0f, -0.5f}, {0.5f, 2.0f, -0.5f}, {-0.5f, 2.0f, -0.5f},
    {-0.5f, 1.0f, 0.5f},  {0.5f, 1.0f, 0.5f},  {0.5f, 2.0f, 0.5f},  {-0.5f, 2.0f, 0.5f}};
static const int faces[6][4] = {
    {0, 3, 2, 1}, {2, 3, 7, 6}, {0, 4, 7, 3}, {1, 2, 6, 5}, {4, 5, 6, 7}, {0, 1, 5, 4}};
static const GLfloat normals[6][3] = {
    {0, 0, -1}, {0, 1, 0}, {-1, 0, 0}, {1, 0, 0}, {0, 0, 1}, {0, -1, 0}};
static const GLfloat colours[6][3] = {
    {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 0}, {1, 0, 1}, {0, 1, 1}};

static void cube(int lit)
{
    int f, k;
    glBegin(GL_QUADS);
    for (f = 0; f < 6; ++f) {
        if (lit) {
            glColor3fv(colours[f]);
            glNormal3fv(normals[f]);
        }
        for (k = 0; k < 4; ++k) glVertex3fv(corners[faces[f][k]]);
    }
    glEnd();
}

static void display(void)
{
    GLfloat shadow[16];
    GLfloat position[4];
    int i;

    for (i = 0; i < 16; ++i) shadow[i] = 0.0f;
    /* project through the light onto y = 0: translate the light to the
       origin, perspective divide by -y / light_y, translate back */
    shadow[0] = 1.0f;
    shadow[5] = 1.0f;
    shadow[10] = 1.0f;
    shadow[7] = -1.0f / light[1];

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    gluLookAt(4.0, 5.0, 7.0, 0.0, 1.0, 0.0, 0.0, 1.0, 0.0);

    position[0] = light[0];
    position[1] = light[1];
    position[2] = light[2];
    position[3] = 1.0f;
    glLightfv(GL_LIGHT0, GL_POSITION, position);

    /* the floor */
    glDisable(GL_LIGHTING);
    glColor3f(0.75f, 0.75f, 0.7f);
    glBegin(GL_QUADS);
    glVertex3f(-4.0f, 0.0f, -4.0f);
    glVertex3f(-4.0f, 0.0f, 4.0f);
    glVertex3f(4.0f, 0.0f, 4.0f);
    glVertex3f(4.0f, 0.0f, -4.0f);
    glEnd();

    /* the shadow, just above the floor so the depth test keeps it */
    glPushMatrix();
    glTranslatef(light[0], light[1] + 0.01f, light[2]);
    glMultMatrixf(shadow);
    glTranslatef(-light[0], -light[1], -light[2]);
    glColor3f(0.2f, 0.2f, 0.2f);
    cube(0);
    glPopMatrix();

    /* the light itself */
    glPushMatrix();
    glTranslatef(light[0], light[1], light[2]);
    glColor3f(1.0f, 1.0f, 0.6f);
    glutSolidSphere(0.1, 8, 8);
    glPopMatrix();

    glEnable(GL_LIGHTING);
    cube(1);
    glutSwapBuffers();
}

static void idle(void)
{
    double t = glutGet(GLUT_ELAPSED_TIME) / 1000.0;
    light[0] = (GLfloat)(2.0 * sin(t * 3.0));
    light[2] = (GLfloat)(2.0 * cos(t * 3.0));
    glutPostRedisplay();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, (double)w / (double)h, 1.0, 30.0);
    glMatrixMode(GL_MODELVIEW);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(400, 300);
    glutCreateWindow("projected_shadow");
    glClearColor(0.3f, 0.4f, 0.6f, 1.0f);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHT0);
    glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutIdleFunc(idle);
    glutMainLoop();
    return 0;
}
