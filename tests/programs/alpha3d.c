/* alpha3d: an opaque lit sphere and a translucent lit cube. The opaque
   object is drawn first with depth writes on; the translucent one is then
   blended over it with glDepthMask(GL_FALSE), so it is still hidden where the
   sphere is in front of it but does not hide the sphere where it is in front.
   'm' moves the cube from behind the sphere to the front, one step per key;
   'r' puts it back; 'w' toggles the depth mask trick (to see the difference). */
#include <stdlib.h>
#include <GL/glut.h>
#include <GL/glu.h>

static GLfloat cubeZ = -3.0f;
static int useDepthMask = 1;

static void init(void)
{
    GLfloat spec[] = { 1.0f, 1.0f, 1.0f, 0.15f };
    GLfloat pos[] = { 0.5f, 0.5f, 1.0f, 0.0f };
    glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT, GL_SHININESS, 60.0f);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glClearColor(0.1f, 0.1f, 0.1f, 0.0f);
}

static void display(void)
{
    GLfloat sphereColour[] = { 0.9f, 0.4f, 0.1f, 1.0f };
    GLfloat cubeColour[] = { 0.2f, 0.4f, 0.9f, 0.6f };

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glPushMatrix();
    glRotatef(15.0f, 1.0f, 0.0f, 0.0f);

    /* the opaque sphere first, writing depth */
    glPushMatrix();
    glTranslatef(-0.3f, 0.0f, 0.0f);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, sphereColour);
    glutSolidSphere(0.9, 32, 24);
    glPopMatrix();

    /* then the translucent cube, blended, depth tested but not written */
    glPushMatrix();
    glTranslatef(0.5f, 0.2f, cubeZ);
    glRotatef(30.0f, 1.0f, 1.0f, 0.0f);
    glEnable(GL_BLEND);
    if (useDepthMask) glDepthMask(GL_FALSE);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, cubeColour);
    glutSolidCube(1.2);
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
    glPopMatrix();

    glPopMatrix();
    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, (double)w / (double)h, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -6.0f);
}

static void keyboard(unsigned char key, int x, int y)
{
    (void)x;
    (void)y;
    switch (key) {
    case 'm': cubeZ += 1.0f; break;
    case 'r': cubeZ = -3.0f; break;
    case 'w': useDepthMask = !useDepthMask; break;
    case 27: exit(0);
    default: return;
    }
    glutPostRedisplay();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(300, 300);
    glutCreateWindow("alpha3d");
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutMainLoop();
    return 0;
}
